# tools (being built)
