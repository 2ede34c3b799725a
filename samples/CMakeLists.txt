# samples (being built)
