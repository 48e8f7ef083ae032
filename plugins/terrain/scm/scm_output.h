// The fields of an SCM soil as files, written at the end of a run:
//
//   <prefix>_sinkage.csv    one line per stored node (the grid file)
//   <prefix>_sinkage.png    sinkage below the undisturbed surface, m
//   <prefix>_height.png     surface height relative to the undisturbed surface, m
//                           (negative in ruts, positive on bulldozed rims)
//   <prefix>_pressure.png   the nodes' last normal pressure, Pa
//   <prefix>_peak_pressure.png  the largest normal pressure of the run, Pa
//   <prefix>_footprint.png  the footprint: white where a node is stored, black elsewhere
//   <prefix>_{sinkage,height,pressure,peak_pressure}.svg   overview: the PNG with its colour bar
//
// The PNGs cover the bounding rectangle of the stored nodes, x to the right
// and y up, one pixel per node; a rectangle wider than the largest image
// side gives each pixel a square block of k x k nodes (k the smallest that
// fits), showing the block's value of largest magnitude (the footprint: any
// stored node).  Field images are RGB in the colour map of image_writer.h
// between the scale given in their text chunks ("Scale Min", "Scale Max",
// "Unit"); the chunks also give the node of the lower left pixel, the
// spacing and the nodes per pixel.
//
// What the soil stores (scm_soil.h): a node is stored from the first step a
// body touches it (or, with bulldozing, soil is heaped on it), so the stored
// nodes are the footprint of the run plus the bulldozed rims.  Pressure is
// the last step's: a node that left contact has pressure 0, so at the end of
// a run only the nodes under the bodies carry pressure.
#pragma once

#include "image_writer.h"
#include "scm_soil.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace motive::plugins::scm {

// One stored node's values.
struct NodeSample {
  int i = 0, j = 0;
  double sinkage = 0;   // m, below the undisturbed surface (z0 - level)
  double pressure = 0;  // Pa, last normal pressure
  double peak_pressure = 0;  // Pa, the largest normal pressure of the run
};

// Where node (i, j) lies: x_min + i spacing, y_min + j spacing (world, m).
struct GridFrame {
  double x_min = 0, y_min = 0, spacing = 1;
};

enum class Field { Sinkage, Height, Pressure, PeakPressure, Footprint };

// A field over the stored nodes' bounding rectangle, in pixel blocks.
struct FieldRaster {
  int i0 = 0, j0 = 0;  // node at the lower left corner of the lower left pixel
  int block = 1;       // nodes per pixel along x and y
  int width = 0, height = 0;
  std::vector<float> values;         // row 0 at the top (largest j); 0 where no node is stored
                                     // (float: the colours have 8 bits; 8 bytes a pixel in all)
  std::vector<std::uint32_t> stored;  // stored nodes per pixel
  double lo = 0, hi = 0;       // the colour scale: the smallest and largest value,
                               // widened to hold 0 (the undisturbed surface)
  double value(int col, int row) const { return values[static_cast<std::size_t>(row) * width + col]; }
};

// The stored nodes of a soil, sorted by (i, j).
std::vector<NodeSample> node_samples(const SoilGrid& soil);

// The field of the samples, at most max_side pixels along x and y.
FieldRaster rasterize(std::span<const NodeSample> nodes, Field field, int max_side);

// The raster in the colour map (Footprint: gray 255 where stored, 0 elsewhere).
Image render(const FieldRaster& raster, Field field);

// Writes the PNG and SVG files of the list above; returns the problems
// (files that cannot be written), empty when all were written.
std::vector<std::string> write_field_files(std::span<const NodeSample> nodes, const GridFrame& frame,
                                           const std::string& prefix, int max_side);

// All files above for a soil, when its parameters give "Output"/"Prefix"
// (and "Largest Image Side"), plus "Sinkage File" and "Sinkage Image" when
// given.  Returns the problems.
std::vector<std::string> write_output_files(const SoilGrid& soil);

// One line per stored node, sorted by (i, j):
// i,j,x [m],y [m],sinkage [m],plastic sinkage [m],pressure [Pa].
// Returns false when the file cannot be written.
bool write_sinkage_csv(const SoilGrid& soil, const std::string& path);

// The bounding rectangle of the stored nodes, one pixel per node, x to the
// right and y up; white is the undisturbed surface, black the deepest
// sinkage (written in a comment line).  Returns false when it cannot be written.
bool write_sinkage_pgm(const SoilGrid& soil, const std::string& path);

}  // namespace motive::plugins::scm
