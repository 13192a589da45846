#pragma once
// Opal needs OpenGL 4.5. Where the system's OpenGL is older, a software rasteriser still runs
// it: Mesa's llvmpipe on Linux, and on Windows the opengl32sw.dll (Mesa llvmpipe) that the
// installer ships beside Qt. Remote Desktop sessions on Windows offer only OpenGL 1.1, so there
// the software one is chosen without being asked. Must run before the QApplication exists.

namespace opal::gui {

// Returns whether the software implementation was chosen, and sets it up if so.
bool chooseOpenGlImplementation(bool software_requested);

// What to tell a user whose OpenGL is too old.
const char* softwareOpenGlHint();

}  // namespace opal::gui
