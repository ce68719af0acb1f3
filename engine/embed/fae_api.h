/* Face Styler embedding API: a small, stable C interface in the spirit of the
 * thesis's FAE integration layer (section 4.7). Loads return 0 on failure
 * (FS_FAE_LastError() says why) and non-zero on success; every display call is
 * safe after a failed load (it then draws nothing). Display calls record into
 * a command buffer the host owns, allocated from the engine's device
 * (FS_FAE_GetVulkan), between FS_FAE_BeginFrame and FS_FAE_EndFrame.
 *
 *   FS_FAE_Init(&config);
 *   FS_FAE_LoadFdp("head/face.fdp"); FS_FAE_LoadFace("head/face.png"); FS_FAE_LoadIris("head/iris.png");
 *   FS_FAE_LoadHair("head/hair.wrl"); FS_FAE_LoadEnvironment("studio.jpg");
 *   per frame: FS_FAE_SetFaps(values); vkBeginCommandBuffer(cmd, ...);
 *              FS_FAE_BeginFrame(cmd); FS_FAE_DisplayEnvironment(cmd);
 *              FS_FAE_DisplayFace(cmd); FS_FAE_DisplayHair(cmd); FS_FAE_EndFrame(cmd);
 *              vkEndCommandBuffer(cmd); submit; wait; FS_FAE_ReadPixels(rgba);
 */
#ifndef FACESTYLER_FAE_API_H
#define FACESTYLER_FAE_API_H

#include <stdint.h>
#include <vulkan/vulkan.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct FS_FAE_Config {
  uint32_t width, height; /* frame size */
  const char* device;     /* Vulkan device index or name part; NULL = the best one */
  int validation;         /* non-zero: VK_LAYER_KHRONOS_validation */
} FS_FAE_Config;

typedef struct FS_FAE_Vulkan {
  VkInstance instance;
  VkPhysicalDevice physicalDevice;
  VkDevice device;
  VkQueue queue;
  uint32_t queueFamily;
} FS_FAE_Vulkan;

int FS_FAE_Init(const FS_FAE_Config* config);
void FS_FAE_Shutdown(void);
const char* FS_FAE_LastError(void);
int FS_FAE_GetVulkan(FS_FAE_Vulkan* out);
/* Validation messages logged so far (0 when validation is off). */
uint32_t FS_FAE_ValidationMessageCount(void);

int FS_FAE_LoadEnvironment(const char* fileName);
void FS_FAE_DisplayEnvironment(VkCommandBuffer cmd);

int FS_FAE_LoadHair(const char* fileName); /* VRML97 hair (thesis Appendix D) and its texture */
void FS_FAE_DisplayHair(VkCommandBuffer cmd);

int FS_FAE_LoadFdp(const char* fileName);  /* calibrates the generic head to an FDP file */
int FS_FAE_LoadFace(const char* fileName); /* the face map (any image format) */
int FS_FAE_LoadIris(const char* fileName); /* the iris cut from the front photo (iris.png), put in both eyes */
/* The photograph's light (lighting.txt, beside albedo.png: load that as the face map to light it again). */
int FS_FAE_LoadLighting(const char* fileName);
/* The light on the head: "photo" (the loaded lighting.txt; flat until one is), "studio" or "flat". */
int FS_FAE_SetLight(const char* name);
void FS_FAE_DisplayFace(VkCommandBuffer cmd);

/* The FAP values of the frame (68 floats, FAP n at values[n - 1], MPEG-4 units). */
void FS_FAE_SetFaps(const float* values);

/* Face texture from memory (RGBA8, rows top first), cached on the GPU until reset. */
int FS_FAE_SetTextureImage(const uint8_t* rgba, uint32_t width, uint32_t height);
void FS_FAE_ResetTextures(void);

int FS_FAE_BeginFrame(VkCommandBuffer cmd);
void FS_FAE_EndFrame(VkCommandBuffer cmd);
/* After the host's submission has completed: the frame as RGBA8 (width * height * 4 bytes). */
int FS_FAE_ReadPixels(uint8_t* rgba);

#ifdef __cplusplus
}
#endif
#endif
