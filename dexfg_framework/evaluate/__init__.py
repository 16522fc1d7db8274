"""Grasp evaluation: wrench-space quality and penetration metrics."""
