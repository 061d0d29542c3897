"""lwr_sweep: parameter sweeps and Monte-Carlo studies of lwr-cosim systems on Dask distributed."""
