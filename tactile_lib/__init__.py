"""tactile_lib — the library behind the tactile workbook.

See DESIGN.md for the layout. Dependencies point one way:
``runtime`` <- ``sim`` <- ``features`` <- algorithms <- ``experiments``, ``recording``, ``viz``.
"""

__version__ = "0.1.0"
