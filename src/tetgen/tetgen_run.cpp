#include "tetgen/tetgen_run.hpp"

#include <tetgen.h>

#include <algorithm>
#include <ctime>
#include <utility>
#include <vector>

#include "hexdom/heap.hpp"

namespace hexdom {

namespace {

using Tet = tetgenmesh::tetrahedron;

// TetGen's own Delaunay recovery (after the boundary recovery of -Y) first queues every face of the mesh, a
// 136-byte record each, and only then flips: at a million cells those records were 1.8 of the TetGen process's
// 2.6 GB, three times the mesh itself. Here the faces go in one slice of tets at a time and each slice is flipped
// before the next is queued. Every face is still tested (a flip queues the faces it makes, and a tet made in the
// place of a dead one is tested again), so the result is locally Delaunay as TetGen's; only the order of the flips
// differs, and the queue never holds more than a slice.
constexpr std::size_t kSlice = std::size_t{1} << 15;

bool alive(const tetgenmesh& m, Tet* t) {
  return t[4] != nullptr && reinterpret_cast<tetgenmesh::point>(t[7]) != m.dummypoint;
}

// Queues the faces of `t` not queued yet from the other side (as TetGen does).
void queue_faces(tetgenmesh& m, Tet* t) {
  tetgenmesh::triface face, across;
  face.tet = t;
  for (face.ver = 0; face.ver < 4; ++face.ver) {
    m.decode(t[face.ver], across);
    if (!m.facemarked(across)) m.flippush(m.flipstack, &face);
  }
}

// What the Lawson flips could not remove: edges removed by flips of up to `delmaxfliplevel` link levels, each
// success followed by a Lawson pass on what it made — TetGen's second phase, unchanged.
void remove_unflipped_edges(tetgenmesh& m, tetgenmesh::flipconstraints& fc) {
  using tetgenmesh_badface = tetgenmesh::badface;
  tetgenbehavior& b = *m.b;
  fc.unflip = 1;
  fc.collectnewtets = 1;
  fc.enqflag = 0;
  m.autofliplinklevel = 1;
  b.fliplinklevel = -1;
  const int star_size = b.flipstarsize;
  b.flipstarsize = 10;

  tetgenmesh::arraypool* queue = m.unflipqueue;
  tetgenmesh::arraypool* next = new tetgenmesh::arraypool(sizeof(tetgenmesh_badface), 10);
  m.unflipqueue = new tetgenmesh::arraypool(sizeof(tetgenmesh_badface), 10);
  while (queue->objects > 0) {
    for (long i = 0; i < queue->objects; ++i) {  // the queue grows while it is read
      auto* edge = static_cast<tetgenmesh_badface*>(fastlookup(queue, i));
      if (!m.getedge(edge->forg, edge->fdest, &edge->tt)) continue;
      if (m.removeedgebyflips(&edge->tt, &fc) == 2) {
        m.tetprism_vol_sum += fc.tetprism_vol_sum;
        fc.tetprism_vol_sum = 0.0;
        for (long j = 0; j < m.cavetetlist->objects; ++j) {
          auto* made = static_cast<tetgenmesh::triface*>(fastlookup(m.cavetetlist, j));
          if (!m.isdeadtet(*made)) queue_faces(m, made->tet);
        }
        m.cavetetlist->restart();
        fc.enqflag = 2;
        m.lawsonflip3d(&fc);
        fc.enqflag = 0;
        for (long j = 0; j < m.unflipqueue->objects; ++j) {
          void* slot = nullptr;
          queue->newindex(&slot);
          *static_cast<tetgenmesh_badface*>(slot) = *static_cast<tetgenmesh_badface*>(fastlookup(m.unflipqueue, j));
        }
        m.unflipqueue->restart();
      } else {
        void* slot = nullptr;
        next->newindex(&slot);
        *static_cast<tetgenmesh_badface*>(slot) = *static_cast<tetgenmesh_badface*>(fastlookup(queue, i));
        fc.tetprism_vol_sum = 0.0;  // a rounding residue of the failed attempt
      }
    }
    queue->restart();
    std::swap(queue, next);
    if (queue->objects > 0) {
      if (m.autofliplinklevel >= b.delmaxfliplevel) break;
      m.autofliplinklevel += b.fliplinklevelinc;
    }
  }
  b.flipstarsize = star_size;
  delete queue;
  delete next;
}

void recover_delaunay(tetgenmesh& m) {
  std::vector<Tet*> tets;
  tets.reserve(static_cast<std::size_t>(m.tetrahedrons->items));
  m.tetprism_vol_sum = 0.0;
  m.tetrahedrons->traversalinit();
  for (Tet* t = m.tetrahedrontraverse(); t != nullptr; t = m.tetrahedrontraverse()) {
    tets.push_back(t);
    auto* p = reinterpret_cast<tetgenmesh::point*>(&t[4]);
    m.tetprism_vol_sum += m.tetprismvol(p[0], p[1], p[2], p[3]);
  }
  tetgenmesh::flipconstraints fc;
  fc.bak_tetprism_vol = m.tetprism_vol_sum * m.b->epsilon * 1e-3;  // TetGen's floor against rounding
  fc.remove_ndelaunay_edge = 1;
  fc.enqflag = 2;
  for (std::size_t begin = 0; begin < tets.size(); begin += kSlice) {
    const std::size_t end = std::min(tets.size(), begin + kSlice);
    for (std::size_t i = begin; i < end; ++i)
      if (alive(m, tets[i])) queue_faces(m, tets[i]);
    m.lawsonflip3d(&fc);
  }
  std::vector<Tet*>().swap(tets);
  if (m.unflipqueue->objects > 0) remove_unflipped_edges(m, fc);
}

}  // namespace

void run_tetgen(const std::string& switches, tetgenio& in, tetgenio& out, const StageProgress& step) {
  tetgenbehavior b;
  std::string s = switches;
  if (!b.parse_commandline(s.data())) throw 10;  // TetGen's code for an input error
  tetgenmesh m;
  m.b = &b;
  m.in = &in;
  m.addin = nullptr;
  m.initializepools();
  m.transfernodes();
  exactinit(b.verbose, b.noexact, b.nostaticfilter, m.xmax - m.xmin, m.ymax - m.ymin, m.zmax - m.zmin);
  // The share of the work each step has done by its end, about (the Delaunay insertion of the points is the most).
  const auto done = [&](double share) {
    if (step) step(share);
  };
  std::clock_t ticks = 0;
  m.incrementaldelaunay(ticks);
  done(0.5);
  if (b.plc) {
    m.meshsurface();
    if (b.nobisect)
      m.recoverboundary(ticks);
    else
      m.constraineddelaunay(ticks);
    done(0.7);
    m.carveholes();
    if (b.nobisect && m.subvertstack->objects > 0) m.suppresssteinerpoints();
    if (b.nobisect) recover_delaunay(m);
    done(0.8);
  }
  if (b.quality) m.delaunayrefinement();
  if (b.plc && b.optlevel > 0) m.optimizemesh();
  done(0.9);
  if (!b.nojettison && (m.dupverts > 0 || m.unuverts > 0)) m.jettisonnodes();
  // The refinement's queue of bad tets (a sixth of its peak) and the recovery's slices are freed by now but still
  // resident: given back before the output arrays are mapped, they do not add to the peak.
  give_back_freed_memory();
  out.firstnumber = in.firstnumber;
  out.mesh_dim = in.mesh_dim;
  m.outnodes(&out);
  if (m.tetrahedrons->items > 0) m.outelements(&out);
  if (b.plc && m.subfaces->items > 0) m.outsubfaces(&out);
  if (b.plc) m.outsubsegments(&out);
  done(1.0);
}

}  // namespace hexdom
