// `motive run --povray DIR`: POV-Ray scene files of the run for offline
// rendering (scripts/render-povray.sh): DIR/scene.inc with the static
// geometry (each body's shapes as a declared object, the terrain as a mesh,
// lights, the sky) and one DIR/frame_NNNNN.pov per output frame placing the
// bodies at their poses with a camera following the chassis.  POV-Ray's
// axes are left-handed with y up; the files keep Motive's (ISO 8855, z up)
// inside one union mirrored by (x, y, z) -> (x, z, y), so the numbers in
// them read as Motive's.
#pragma once

#include "scene_recorder.h"

#include <string>

namespace motive::cli {

// Makes DIR (and its parents) if needed; returns an empty string, or why it
// cannot be written (a file there, no permission).
std::string prepare_povray_dir(const std::string& dir);

// Writes scene.inc and the frames; returns an empty string, or the error.
std::string write_povray(const std::string& dir, const Scene& scene, const SceneRecording& rec);

}  // namespace motive::cli
