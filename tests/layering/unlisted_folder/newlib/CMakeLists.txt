# A library folder nobody listed in scripts/check-layering.py (its test must report it).
add_library(newlib STATIC newlib.cpp)
