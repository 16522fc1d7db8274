"""DexFG-Net: the Variational Grasp Sampler, the Iterative Grasp RefineNet, their training and
planning from a single-view point cloud (shape completion lives in :mod:`dexfg_framework.shape`)."""
