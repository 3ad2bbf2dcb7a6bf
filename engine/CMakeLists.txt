# The DEM engine and the virtual laboratory (filled in by the engine work).
