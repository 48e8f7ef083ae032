// Wavefront OBJ meshes (kernel/src/contact_shapes.cpp, read_obj_mesh): the
// bytes go to a file, read into a contact mesh.
#include "fuzz_targets.h"

#include "fuzz_input.h"
#include "motive/kernel/contact.h"

namespace motive::fuzz {

std::string load_obj(const std::uint8_t* data, std::size_t size) {
  static InputFile file("obj", ".obj");
  try {
    (void)motive::read_obj_mesh(file.write(data, size));
    return {};
  } catch (const motive::ModelError& e) {
    return e.what();
  }
}

}  // namespace motive::fuzz

MOTIVE_FUZZ_ENTRY(load_obj)
