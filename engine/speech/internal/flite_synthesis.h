// The second synthesis engine: CMU Flite (Debian's flite1-dev) and its US
// English voices, behind the same Speech as espeak-ng: the sound, and each
// phoneme (Flite's segments, named in IPA) and word at its sample.
#pragma once

#include "speech/synthesis.h"

#include <string>
#include <string_view>
#include <vector>

namespace facestyler {

// Flite's voices, as `SpeechOptions::voice` names them: "flite:slt", ...
std::vector<VoiceInfo> fliteVoices();

// `voice` without its "flite:" prefix. Throws Error(InvalidInput) for an
// unknown voice or text Flite makes no sound of.
Speech synthesizeWithFlite(std::string_view text, const std::string& voice, int rate);

}  // namespace facestyler
