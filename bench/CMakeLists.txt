# bench (being built)
