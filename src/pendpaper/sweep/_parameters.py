"""The parameters a study varies, shared by the sweeps (:mod:`pendpaper.sweep`) and the sensitivities."""

from __future__ import annotations

PARAMETERS = ("mass", "length", "stiffness", "cart_mass", "mass_scale", "g")
"""What :func:`vary` can sweep: a link's mass, length or hinge stiffness, the cart's mass, every mass at once, g."""
PER_LINK = ("mass", "length", "stiffness")
"""The parameters of one link, which need ``link``."""
