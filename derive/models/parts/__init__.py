"""Model parts shared by several model files (not models themselves)."""
