"""Chapter 00's rerun layout: the skin patch descending onto an object, beside its proximity reading."""

from __future__ import annotations

__all__ = ["blueprint"]


def blueprint():
    """Viewer layout for ``00_start_here``: the 3-D patch and the proximity time series."""
    import rerun.blueprint as rrb

    return rrb.Blueprint(rrb.Horizontal(
        rrb.Spatial3DView(origin="world", name="skin patch"),
        rrb.TimeSeriesView(origin="skin", name="proximity reading")))
