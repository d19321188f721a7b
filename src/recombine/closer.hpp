// The closing of open quad faces (src/recombine/conform.cpp): a quad of a chosen cell that faces two tets is
// closed by a pyramid on them, by a star over the cavity behind it (centred on one of its vertices, else on a new
// point), or by TetGen on the cavity as the last resort.
#pragma once
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "hexdom/quality.hpp"
#include "internal.hpp"

namespace hexdom::recombination {

// A closing cell must be above the worst of the tets it replaces, within [star_min_quality, the closing quality]
// (RecombineOptions::closing_quality, 0.1): a closing never makes a cell below 0.1 where the tets were better, and
// never one below 0.02.
constexpr double star_min_quality = 0.02;
constexpr int star_growth_rounds = 8;
constexpr std::size_t max_star_quads = 24;
constexpr int remesh_rings = 2;  // a cavity larger than this is not star-shaped in practice

struct OpenQuad {
  std::array<int, 4> v;     // outward from its cell: into the region to close
  int owner;                // candidate index
  std::array<Key3, 2> tri;  // the two tet faces behind it (one diagonal), when found
  std::array<int, 2> tet{-1, -1};
};

// The tets of a cavity and the open quads it closes, by their two triangles.
struct Cavity {
  explicit Cavity(const std::vector<const OpenQuad*>& quads) {
    for (const OpenQuad* q : quads) take(q);
  }
  void take(const OpenQuad* q) {
    quad_of[q->tri[0]] = quad_of[q->tri[1]] = q;
    for (int t : q->tet)
      if (t >= 0) tets.push_back(t);
  }
  std::vector<int> tets;
  std::map<Key3, const OpenQuad*> quad_of;
};

class Closer {
 public:
  // Over the tets of `m` still free (`free_tet`, updated as tets are used); new points go to `points`.
  Closer(const TetMesh& m, std::vector<char>& free_tet, std::vector<Point>& points, double closing_quality);

  // The open quads of the layout: a cavity that reaches one of them must close it too.
  void set_open_quads(const std::vector<OpenQuad>& open);

  // The two tets behind a quad share their fourth vertex: one pyramid.
  bool pyramid(const OpenQuad& q, std::vector<Cell>& out);

  // A star over the cavity made of the tets behind `quads` (grown where needed): centred on one of the cavity's
  // vertices if it is star-shaped from one (no new point), else on a new point. `quads` may grow: an open quad
  // whose triangle the cavity reaches must be closed by the same star.
  bool star(std::vector<const OpenQuad*>& quads, std::vector<Cell>& out);

  // The last resort, as the cavity is: a pyramid on each quad with a new apex a little inside, and TetGen for
  // the rest of the cavity (its faces kept, interior points allowed). The cavity's surface is validated first, so
  // a pyramid that pokes through a face makes this fail cleanly.
  bool remesh(std::vector<const OpenQuad*>& quads, std::vector<Cell>& out);

  bool is_closed(const OpenQuad* q) const { return closed_.count(q) > 0; }
  // The free tet behind a triangle, other than `not_this` and in its region: a face two solids share bounds a
  // cavity as the boundary does.
  int tet_at(const Key3& k, int not_this = -1) const {
    const auto it = by_face_.find(k);
    if (it == by_face_.end()) return -1;
    for (int t : it->second)
      if (t >= 0 && t != not_this && free_[t] &&
          (not_this < 0 ||
           m_.region_of(static_cast<std::size_t>(t)) == m_.region_of(static_cast<std::size_t>(not_this))))
        return t;
    return -1;
  }
  std::size_t vertex_stars() const { return vertex_stars_; }
  // Every tet a closing took, in order: a group's closing took those after the count before it.
  const std::vector<int>& taken() const { return taken_; }
  const std::vector<Point>& points() const { return points_; }
  // The floor of the cells that replace `tets` (see star_min_quality).
  double closing_floor(const std::vector<int>& tets) const;
  // Adds the free tets around the quad's diagonal between its two tets (the fan from one to the other); false if
  // one is missing or taken, the fan is long, or (given a sorted `cavity`) a tet behind an open quad outside it.
  bool walk_diagonal_fan(const OpenQuad& q, std::vector<int>& tets, const std::vector<int>* cavity = nullptr) const;

 private:
  // Faces of a set of tets, oriented into it, with how many of the tets have each.
  struct Face {
    int count;
    std::array<int, 3> v;
    int tet;
  };
  // A cavity's faces by their sorted vertices, in that order: built and walked, never searched.
  using FaceList = std::vector<std::pair<Key3, Face>>;
  FaceList faces_of(const std::vector<int>& tets) const;
  // Every tet listed free and in the region of the first (the region the cells made of them are in).
  bool free_in_one_region(const std::vector<int>& tets) const {
    for (int t : tets)
      if (t < 0 || !free_[t] ||
          m_.region_of(static_cast<std::size_t>(t)) != m_.region_of(static_cast<std::size_t>(tets[0])))
        return false;
    return true;
  }
  void take(const std::vector<int>& tets) {
    for (int t : tets) free_[t] = 0;
    taken_.insert(taken_.end(), tets.begin(), tets.end());
  }
  int region_of(const std::vector<int>& tets) const { return m_.region_of(static_cast<std::size_t>(tets.front())); }
  Point volume_centroid(const std::vector<int>& tets) const;

  bool try_remesh(std::vector<const OpenQuad*>& quads, Cavity& cav, std::vector<Cell>& out);

  // What a star is built over: the quads it closes (by their triangles) and the cavity's tets, sorted.
  struct StarSite {
    const std::vector<const OpenQuad*>& quads;
    const std::map<Key3, const OpenQuad*>& quad_of;
    const std::vector<int>& cavity;
  };
  // The cells of a star over a cavity's boundary `faces` before its centre is chosen, in the faces' order: a pyramid
  // on each quad (once, at the first of its triangles), a tet on each other boundary face, the centre's slot empty.
  // A pattern search evaluates hundreds of centres over one base: the faces are looked up once.
  struct StarBase {
    struct Entry {
      Cell cell;                    // the centre goes to v[4] (pyramid) or v[3] (tet)
      Key3 face;                    // its boundary face (a pyramid: the quad's first triangle met)
      int tet;                      // the cavity's tet on that face
      MovingVertexQuality quality;  // the cell's, as the centre moves
    };
    std::vector<Entry> entries;
    bool every_quad = true;  // false when a quad has not both its triangles on the boundary
  };
  StarBase star_base(const StarSite& site, const FaceList& faces) const;
  // The star's cells for a centre `apex`: a pyramid on each quad, a tet on each other face of the base (not the
  // faces around the apex when it is one of the cavity's vertices); returns the worst quality, -1 when a quad is
  // not on the boundary. Evaluating only (no `cells`, no `grow`), it stops as soon as the worst is down to `stop_at`
  // and starts with the cell that stopped the last evaluation (`*hot`): the same cells fail for nearby centres, and
  // the worst of all is the same in any order. `grow` gets the free tets behind the faces the centre does not see
  // well: those whose cell is not above `floor`.
  double cone(const StarSite& site, const StarBase& base, int apex, std::vector<Cell>* cells, std::vector<int>* grow,
              double floor = star_min_quality, double stop_at = -HUGE_VAL, std::size_t* hot = nullptr);
  // The star centred on the best vertex of the cavity `tets` (faces `tet_faces`) it is star-shaped from, if any.
  bool star_on_a_vertex(const StarSite& site, const std::vector<int>& tets, const FaceList& tet_faces,
                        std::vector<Cell>& out);
  // Whether a cavity with these faces meets an open quad the site does not close.
  bool reaches_another_quad(const StarSite& site, const FaceList& faces) const;
  // The same on the cavity grown by some tets, if that adds any and reaches no other open quad.
  bool star_on_a_vertex_of_grown(const StarSite& site, std::vector<int> grown, std::vector<Cell>& out);
  // The star on a new point, placed by a pattern search from the mean of the cavity's boundary vertices; when no
  // centre is good enough, `grow` gets the tets the cavity may take.
  bool star_on_a_new_point(const StarSite& site, const FaceList& faces, std::vector<Cell>& out, std::vector<int>& grow);

  // The vertex of tet t not on its face f.
  int apex(int t, const Key3& f) const {
    for (int x : m_.tets[t])
      if (x != f[0] && x != f[1] && x != f[2]) return x;
    return -1;
  }

  const TetMesh& m_;
  std::vector<char>& free_;
  std::vector<Point>& points_;
  double closing_quality_;
  FaceMap<std::array<int, 2>> by_face_ = {};
  std::map<Key3, const OpenQuad*> any_quad_ = {};
  std::set<const OpenQuad*> closed_ = {};
  std::set<int> behind_open_quad_ = {};
  std::size_t vertex_stars_ = 0;  // stars centred on a vertex of their cavity
  std::vector<int> taken_ = {};
};

}  // namespace hexdom::recombination
