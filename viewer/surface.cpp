#include "surface.h"

#include "window.h"

namespace facestyler::viewer {

Surface::Surface(VkInstance instance, const Window& window)
    : instance_(instance), surface_(window.createSurface(instance)) {}

Surface::~Surface() { vkDestroySurfaceKHR(instance_, surface_, nullptr); }

}  // namespace facestyler::viewer
