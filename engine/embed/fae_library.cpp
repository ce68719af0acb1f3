// libfacestyler.so: the C API (embed/fae_api.h) as a shared library for other
// programs. The entry points come from the embed module, linked whole; the
// version script (fae_exports.map) exports FS_FAE_* and hides the engine.
#include "embed/fae_api.h"
