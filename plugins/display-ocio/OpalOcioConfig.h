#pragma once
// Opal's own OpenColorIO config, built from OCIO 2.1's builtin transforms (2.1 has no built-in
// configs). The scene reference is linear Rec.709 with a D65 white, what the renderer writes.
//   displays: sRGB, Display P3 (P3-D65 primaries, sRGB transfer), Rec.709 (BT.1886, gamma 2.4)
//   views:    Standard (the display encoding of the scene values, clipped)
//             Filmic   (the ACES 1.0 SDR video output transform, then the display encoding)

#include <OpenColorIO/OpenColorIO.h>

namespace opal::display {

OCIO_NAMESPACE::ConstConfigRcPtr buildOpalConfig();

// $OCIO's config when the variable is set (a failure to read it is an error, not a silent
// fallback), otherwise Opal's own.
OCIO_NAMESPACE::ConstConfigRcPtr loadConfig();

}  // namespace opal::display
