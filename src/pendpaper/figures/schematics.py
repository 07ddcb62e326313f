"""Paper figures (module schematics); see pendpaper.figures."""
