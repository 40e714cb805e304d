// The sphere–mesh contact rule (docs/physics.md "Sphere–wall contact"): a sphere gets one
// contact per distinct contact feature of a mesh. Each nearby triangle proposes its
// closest point, classified as lying on the face, on one of its edges or on one of
// its corners; proposals are then reduced:
//   - a face proposal always stands;
//   - an edge proposal stands only if none of the edge's triangles proposed its face
//     (otherwise the sphere lies over that face, as on a flat tiling or in a valley)
//     and each of them proposed this same point: a closest point is a contact only
//     where the distance over the mesh is a local minimum, and the edge of a coplanar
//     neighbour in reach of a sphere that lies over a third triangle (a floor of strips
//     narrower than the contact) is not one;
//   - a vertex proposal stands only if no triangle or edge at that vertex stands and
//     each triangle at it proposed this same point;
//   - proposals of the same feature from several triangles count once, and an edge or
//     vertex proposal at the same point as a standing contact (round-off at a shared
//     corner of a flat tiling) is dropped.
// So a sphere on coplanar triangles feels one plane wherever it sits, a sphere on a
// convex ridge one contact, and a sphere in a concave valley touching both faces two.
#pragma once

#include <cstdint>

#include "sandwall/core/vec3.hpp"
#include "sandwall/walls/tri_mesh.hpp"

namespace sandwall {

enum class TriangleRegion : std::uint8_t { face, edge0, edge1, edge2, vertex0, vertex1, vertex2 };

struct TrianglePoint {
  Vec3 point;
  TriangleRegion region = TriangleRegion::face;
};

// Closest point of triangle (a, b, c) to p, with the region it lies in
// (edge k joins corners k and k+1).
TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

struct MeshContactPoint {
  std::uint32_t feature = 0;  // TriMesh global feature identity
  Vec3 point;                 // m, closest point on the mesh (mesh frame)
  double distance = 0.0;      // m, from the sphere centre
};

// Contacts of the sphere (centre, radius), both in the mesh frame, with the listed
// candidate triangles. Writes at most `capacity` contacts, ordered by feature
// identity, and returns how many there are (a value above `capacity` means that
// the rest did not fit).
int find_mesh_contacts(const TriMesh& mesh, const std::uint32_t* candidates, std::size_t candidate_count,
                       const Vec3& centre, double radius, MeshContactPoint* out, int capacity);

}  // namespace sandwall
