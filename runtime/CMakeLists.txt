# The headless Vulkan runtime (issue 3) lives here.
