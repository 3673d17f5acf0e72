# The module's version: the project version of the repository and of modules/slc, and the package's.
set(SLC_VERSION 0.1.0)
