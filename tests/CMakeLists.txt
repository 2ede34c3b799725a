# tests (being built)
