# vulkan (being built)
