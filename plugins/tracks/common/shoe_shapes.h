// The "Shoe Shapes" and "Shoe Materials" of Chrono's segmented track-shoe
// files (TrackShoeDoublePin; the same keys as TrackShoeSinglePin's), read
// into kernel contact shapes, and the placing of shoe contact shapes with the
// running gear's contact filters (plugin_api/subsystem.h): ground-contact
// shapes touch the terrain only, the others the running gear's wheels only.
//
// Key meanings: Chrono::Vehicle TrackShoeDoublePin::Create and
// utils::ChBodyGeometry (release 9/10): BOX "Dimensions" are full lengths,
// CYLINDER "Length" is the full length along "Axis"; "Ground Contact" marks
// the shapes of the ground geometry.
#pragma once

#include "motive/plugin_api/plugin_api.h"

#include <string>
#include <vector>

namespace motive::plugins::tracks {

inline constexpr motive_param kShoeShapeParams[] = {
    param::string("Type", "BOX, CYLINDER or SPHERE (HULL and MESH: not supported yet)"),
    param::boolean("Ground Contact", "touches the terrain (else the wheels only)").optional("false"),
    param::vector3("Location", "m", "shape centre on the shoe").optional("[0, 0, 0]"),
    param::quaternion("Orientation", "BOX: rotation on the shoe").optional("[1, 0, 0, 0]"),
    param::vector3("Dimensions", "m", "BOX: full lengths along its axes").optional(),
    param::vector3("Axis", "", "CYLINDER: its axis on the shoe").optional(),
    param::number("Radius", "m", "CYLINDER, SPHERE: radius").optional().greater_than(0),
    param::number("Length", "m", "CYLINDER: full length").optional().greater_than(0),
    param::string("Filename", "HULL, MESH: geometry file (not supported yet)").optional(),
    param::number("Contact Radius", "m", "MESH: contact radius (not supported yet)").optional(),
    param::integer("Material Index", "index in Shoe Materials").at_least(0),
};

struct ShoeShape {
  ContactShape shape;  // on the shoe body
  int material = 0;    // index into the shoe's materials
  bool ground = false;
};

// One "Shoe Shapes" entry; throws ConfigError naming the key (with
// `context`, e.g. " [TrackShoe TrackShoeDoublePin]").
ShoeShape read_shoe_shape(const ConfigValue& node, int num_materials, const std::string& context);

// Adds the shapes to `body`, named name_shape0, ...; returns how many.
int add_shoe_shapes(System& system, BodyId body, const std::string& name, const std::vector<ShoeShape>& shapes,
                    const std::vector<ContactMaterial>& materials);

// Adds one box of full lengths `dimensions` at p_BS on `body`, in the shoe
// group with the given mask.
void add_shoe_box(System& system, BodyId body, const std::string& name, const Vec3& dimensions, const Vec3& p_BS,
                  const ContactMaterial& material, std::uint32_t mask);

}  // namespace motive::plugins::tracks
