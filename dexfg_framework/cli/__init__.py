"""The ``dexfg`` command line.

Every command imports what it needs inside its own function (no per-line comment there): that keeps
``dexfg --help`` and ``dexfg --version`` from loading torch, MuJoCo and the plugins.
"""
