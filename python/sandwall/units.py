"""Angles: sandwall works in radians inside (SI), configurations speak degrees."""

import math


def radians(deg):
    """An angle given in degrees, in radians (for Material.friction_angle and the like)."""
    return deg * math.pi / 180.0


def degrees(rad):
    """An angle given in radians, in degrees."""
    return rad * 180.0 / math.pi
