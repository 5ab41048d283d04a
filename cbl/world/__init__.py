"""Objects Dexter works with and the scene files that place them."""
