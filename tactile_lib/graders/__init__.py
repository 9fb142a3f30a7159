"""Graders of each chapter's exercises (``import tactile_lib.graders.ch00`` registers chapter 00's)."""
