"""Test configuration: the hypothesis profiles (tests/profiles.py) load before any test module."""

import profiles  # noqa: F401  (registers and loads the profile)
