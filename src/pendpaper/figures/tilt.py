"""Paper figures (module tilt); see pendpaper.figures."""
