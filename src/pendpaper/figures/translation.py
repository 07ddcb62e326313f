"""Paper figures (module translation); see pendpaper.figures."""
