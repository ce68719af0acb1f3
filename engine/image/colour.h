// Colour science for comparing colours as people see them: sRGB to CIE L*a*b*
// (D65) and the CIEDE2000 colour difference (Sharma, Wu and Dalal 2005).
#pragma once

#include <glm/glm.hpp>

namespace facestyler {

// sRGB in [0, 1] (encoded) to L*a*b*.
glm::vec3 srgbToLab(const glm::vec3& srgb);
// Linear-light RGB in [0, 1] to L*a*b*.
glm::vec3 linearToLab(const glm::vec3& linear);
// The CIEDE2000 difference of two L*a*b* colours (1: about a just-noticeable difference).
float deltaE2000(const glm::vec3& lab1, const glm::vec3& lab2);

}  // namespace facestyler
