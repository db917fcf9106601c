"""setuptools entry of the coneatt Python package: the cffi extension is declared here (cffi's
setuptools hook reads cffi_modules); everything else is in pyproject.toml. Build it with
`make python`, which sets the variables coneatt/_build.py needs."""
from setuptools import setup

setup(cffi_modules=["coneatt/_build.py:make_builder"])
