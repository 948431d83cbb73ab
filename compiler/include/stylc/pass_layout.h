#pragma once
// How a style's screen-pass work is split into passes (passes/partition.h builds it, each screen
// pass kind of passes/screen_pass_kind.h finding its own; passes/pass_graph.h turns it into the
// passes a back end emits). Everything fuses into the one style pass, except what needs
// neighbouring pixels of a computed image. LIC, the one kind so far:
//   1. a pre-pass writes every scalar the LIC passes read (each smeared noise, and the guide of
//      each gradient field), packed four to an RGBA32F attachment, whose channel 0 is always the
//      surface key: the depth where covered, NaN elsewhere. A LIC sample then tests whether a
//      texel is on the centre's surface and reads its value in one fetch;
//   2. with quality.lic_field: half, one field pass per distinct direction field (a guide, or
//      the tangents), at half resolution: the LIC passes read their directions from it, and
//      LIC passes turning the same field by different angles share it;
//   3. one LIC pass per distinct Lic node (CSE already made equal noise-and-guide pairs one);
//   4. the style pass reads each LIC pass's result.
// A style without LIC is the style pass alone.
//
// The distance passes (passes/distance_passes.h), for contour, outside, sculpt and layers with
// `extend`: a contour seed pass over the G-buffer, its jump passes, and for sculpt a centre-line
// seed pass and its jump passes; the style pass reads the last image of each flood.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "stylc/distance.h"

namespace stylc {

struct PrepassChannel {
  // Surface: the key (depth where covered, NaN elsewhere), channel 0 of every attachment.
  enum class Kind { Noise, Node, Surface } kind = Kind::Noise;
  int noise = -1;      // Noise: Module::noises index
  uint32_t node = 0;   // Node: the guide expression (an ir::NodeId)
};

struct LicPass {
  uint32_t node = 0;  // the Lic node (an ir::NodeId)
  int noise = -1;
  int noise_channel = -1;
  int guide_channel = -1;  // -1 for field: tangent
  int field = -1;          // its FieldPass with lic_field: half, else -1
};

// A half-resolution direction field: the screen gradient of a pre-pass channel, or the tangents.
struct FieldPass {
  int guide_channel = -1;  // -1: the tangents
};

// The distance passes' work: one contour flood and at most one centre-line flood per style,
// shared by every layer (their seeds depend on the G-buffer only).
struct DistanceWork {
  bool contour = false;  // contour, outside, sculpt or a layer with extend is live
  bool centre = false;   // sculpt is live
  DistanceSettings settings;
};

struct PassLayout {
  std::vector<PrepassChannel> channels;  // the pre-pass's, shared by every screen pass kind
  // LIC's work.
  std::vector<FieldPass> fields;  // empty with lic_field: full
  std::vector<LicPass> lics;      // in the order of the style pass's Lic nodes
  bool has_lic() const { return !lics.empty(); }
  DistanceWork distance;
  int attachments() const { return static_cast<int>((channels.size() + 3) / 4); }
  // Index of the LIC pass computing `node`, or -1.
  int lic_index(uint32_t node) const {
    for (size_t i = 0; i < lics.size(); ++i)
      if (lics[i].node == node) return static_cast<int>(i);
    return -1;
  }
};

// The screen pass kinds' names ("lic"), in the order their passes run: a runtime's CPU twin of
// each is looked up by it.
std::vector<std::string> screen_pass_kind_names();

}  // namespace stylc
