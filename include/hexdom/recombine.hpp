// Recombination of a tetrahedral mesh into a conforming hex-dominant mesh (the paper's section 2):
// candidate cells from the tets, their conflicts, a maximum-weight independent set, then conformity.
#pragma once
#include <cstddef>
#include <string>

#include "hexdom/defaults.hpp"
#include "hexdom/mixed_mesh.hpp"
#include "hexdom/progress.hpp"
#include "hexdom/tet_mesh.hpp"

namespace hexdom {

enum class RecombineLevel { hex, hex_prism, hex_prism_pyramid };
enum class SelectionWeight { quality, count, volume };
enum class Conformity { conforming, none };

struct RecombineOptions {
  RecombineLevel level = RecombineLevel::hex_prism_pyramid;
  SelectionWeight weight = SelectionWeight::quality;
  Conformity conformity = Conformity::conforming;
  double min_quality = defaults::min_quality;  // minimum scaled Jacobian of a candidate
  // Largest angle between the two triangle normals of a candidate's quad face (either diagonal): up to, not past,
  // the 45 degrees at which finite-element codes start to warn about a warped quad face (Nastran's QUADWARPTOL,
  // PENTFACEWARPTOL). Smaller limits lose hexahedra on curved CAD parts (docs/benchmarks.md).
  double max_warp_degrees = defaults::max_warp_degrees;
  int local_search_passes = defaults::local_search_passes;  // sweeps of (1,2)-swap improvement after greedy; 0: none
  // A cell that closes a quad face must be above this or, where the tets it replaces are worse, above the worst of
  // them (and above 0.02 whatever they are): the closing makes no poor cell where there was none.
  double closing_quality = defaults::closing_quality;
  // Rounds of iterated local search after the swaps, per hex candidate; 0: none.
  int iterated_search_rounds = defaults::iterated_search_rounds;
  // Selections again, each without the hexes the conformity gave back before (their quads could not be closed); the
  // last one's mesh is the result. 0: none.
  int reselections = defaults::reselections;
  StageProgress progress;  // at the end of each phase (candidates, conflicts, selection, conformity)
};

struct RecombineStats {
  std::size_t tets_in = 0;
  std::size_t hex_candidates = 0, prism_candidates = 0;
  std::size_t conflicting_candidates = 0;  // candidates the greedy selection left out for a conflict
  std::size_t greedy_hexes = 0, hexes_from_local_search = 0, hexes_from_iterated_search = 0;
  std::size_t selected_hexes = 0, selected_prisms = 0;
  std::size_t dropped_for_conformity = 0;  // selected cells given back to tets because a quad face could not be closed
  std::size_t closing_pyramids = 0;        // pyramids made from two tets to close a quad face
  std::size_t closing_vertex_stars = 0;    // of the stars, those centred on a vertex of their cavity (no new point)
  std::size_t closing_stars = 0;           // cavities closed by a new centre point (pyramids on quads, tets)
  std::size_t remeshed_cavities = 0;       // cavities closed by pyramids on new apexes and TetGen
  std::size_t remesh_points = 0;           // points those remeshings added (each other star adds its centre)
  std::size_t slivers_absorbed = 0;        // flat tets on a quad face, removed
  std::size_t boundary_pyramids = 0;       // pairs of tets on a boundary quad made one pyramid
  std::size_t octahedron_pyramids = 0;     // four tets around an edge made two pyramids
  std::size_t hanging_quads = 0;           // with Conformity::none
  double seconds_candidates = 0, seconds_conflicts = 0, seconds_selection = 0, seconds_conformity = 0;
};

// The input must be a valid tet mesh: positive tets, every face shared by at most two (checked: Error otherwise).
MixedMesh recombine(const TetMesh& tets, const RecombineOptions& options = {}, RecombineStats* stats = nullptr);

// Checks a tet mesh for recombination; throws Error(invalid_geometry) with the counts when it is not usable.
void require_valid_tet_mesh(const TetMesh& tets, const std::string& name);

// The tets of a mixed mesh that holds only tets (as read from a file), with its boundary faces and, when it has more
// than one volume group (or one other than 0), each tet's group as its region: the recombination keeps them apart.
TetMesh tet_mesh_of(const MixedMesh& mesh, const std::string& name);

}  // namespace hexdom
