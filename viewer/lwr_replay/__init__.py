"""lwr_replay: writes a self-contained HTML 3D replay of an lwr-cosim result CSV."""
