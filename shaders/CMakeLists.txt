# shaders (being built)
