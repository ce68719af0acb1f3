// tinygltf's implementation (Debian's libtinygltf-dev header), compiled here
// rather than linked from libtinygltf.so: libdraco (an assimp dependency)
// carries its own, differently built copy of the same symbols, and which one
// a program gets would depend on the link order. Images are encoded and
// decoded by OpenImageIO, not stb (TINYGLTF_NO_STB_IMAGE* are defined for
// every file that includes the header: engine/CMakeLists.txt).
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
