// kernel/contact: triangle and quad contacts, filed by degeneracy. Oracles:
// configurations whose answer is known by construction, and metamorphic
// variants (arguments swapped, corners rotated, exact translations).
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/contact.h"

namespace hexgap {
namespace {

IndexedTriangle T(Vec3 a, Vec3 b, Vec3 c, Index i, Index j, Index k) { return {{a, b, c}, {i, j, k}}; }

// Checks the classification and its metamorphic variants.
void expect_contact(const IndexedTriangle& t, const IndexedTriangle& u, Contact want) {
  EXPECT_EQ(classify_triangles(t, u), want);
  EXPECT_EQ(classify_triangles(u, t), want) << "swapped";
  IndexedTriangle tr{{t.p[1], t.p[2], t.p[0]}, {t.id[1], t.id[2], t.id[0]}};
  IndexedTriangle ur{{u.p[2], u.p[0], u.p[1]}, {u.id[2], u.id[0], u.id[1]}};
  EXPECT_EQ(classify_triangles(tr, ur), want) << "rotated";
  IndexedTriangle tf{{t.p[0], t.p[2], t.p[1]}, {t.id[0], t.id[2], t.id[1]}};
  EXPECT_EQ(classify_triangles(tf, u), want) << "flipped";
  for (double shift : {1024.0, -0.5, 3.0 * (1 << 20)}) {
    // Only translations that are exact for every coordinate keep the geometry.
    IndexedTriangle ts = t, us = u;
    bool exact = true;
    for (auto* tri : {&ts, &us})
      for (auto& p : tri->p) {
        Vec3 q = p + Vec3{shift, -shift, shift};
        exact = exact && same_coordinates(q - Vec3{shift, -shift, shift}, p);
        p = q;
      }
    if (exact) {
      EXPECT_EQ(classify_triangles(ts, us), want) << "translated by " << shift;
    }
  }
}

const Vec3 O{0, 0, 0}, X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};

TEST(Contact, DisjointAndCrossingWithoutSharedVertices) {
  expect_contact(T(O, X, Y, 0, 1, 2), T(Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{0, 1, 1}, 3, 4, 5), Contact::Disjoint);
  expect_contact(T(O, X, Y, 0, 1, 2), T(Vec3{0.2, 0.2, -1}, Vec3{0.2, 0.2, 1}, Vec3{2, 2, 0.5}, 3, 4, 5),
                 Contact::Crossing);
}

TEST(Contact, CoplanarOverlappingTrianglesCross) {
  expect_contact(T(O, X, Y, 0, 1, 2), T(Vec3{0.1, 0.1, 0}, Vec3{2, 0.1, 0}, Vec3{0.1, 2, 0}, 3, 4, 5),
                 Contact::Crossing);
  // coplanar, apart
  expect_contact(T(O, X, Y, 0, 1, 2), T(Vec3{2, 2, 0}, Vec3{3, 2, 0}, Vec3{2, 3, 0}, 3, 4, 5), Contact::Disjoint);
}

TEST(Contact, VertexExactlyOnAFaceIsACrossing) {
  expect_contact(T(O, X, Y, 0, 1, 2), T(Vec3{0.25, 0.25, 0}, Vec3{0.25, 0.25, 1}, Vec3{1, 1, 1}, 3, 4, 5),
                 Contact::Crossing);
  // ...one ulp above is disjoint.
  double above = std::nextafter(0.0, 1.0);
  expect_contact(T(O, X, Y, 0, 1, 2), T(Vec3{0.25, 0.25, above}, Vec3{0.25, 0.25, 1}, Vec3{1, 1, 1}, 3, 4, 5),
                 Contact::Disjoint);
}

TEST(Contact, EdgeExactlyOnAnEdgeIsACrossing) {
  // u's edge lies on t's edge O-X (collinear overlap), u above the plane
  expect_contact(T(O, X, Y, 0, 1, 2), T(Vec3{0.2, 0, 0}, Vec3{0.8, 0, 0}, Vec3{0.5, -1, 1}, 3, 4, 5),
                 Contact::Crossing);
}

TEST(Contact, SharedVertexOnly) {
  expect_contact(T(O, X, Y, 0, 1, 2), T(O, Vec3{-1, 0, 0}, Vec3{0, -1, 0.5}, 0, 3, 4), Contact::SharedVertex);
  // Same geometry with a different index at the common point: a crossing.
  expect_contact(T(O, X, Y, 0, 1, 2), T(O, Vec3{-1, 0, 0}, Vec3{0, -1, 0.5}, 9, 3, 4), Contact::Crossing);
  // Shared vertex, coplanar, wedges overlapping: crossing.
  expect_contact(T(O, X, Y, 0, 1, 2), T(O, Vec3{1, 1, 0}, Vec3{-1, 2, 0}, 0, 3, 4), Contact::Crossing);
  // Shared vertex, coplanar, wedges touching along a ray only (edge O-Y on edge O-(0,2)): crossing.
  expect_contact(T(O, X, Y, 0, 1, 2), T(O, Vec3{0, 2, 0}, Vec3{-1, 1, 0}, 0, 3, 4), Contact::Crossing);
  // Shared vertex, piercing through the other's interior.
  expect_contact(T(O, X, Y, 0, 1, 2), T(O, Vec3{0.3, 0.3, 1}, Vec3{0.3, 0.3, -1}, 0, 3, 4), Contact::Crossing);
}

TEST(Contact, SharedEdge) {
  expect_contact(T(O, X, Y, 0, 1, 2), T(X, O, Vec3{0.5, -1, 0}, 1, 0, 3),
                 Contact::SharedEdge);  // coplanar, opposite sides
  expect_contact(T(O, X, Y, 0, 1, 2), T(X, O, Vec3{0.5, 0, 1}, 1, 0, 3), Contact::SharedEdge);  // a fold
  expect_contact(T(O, X, Y, 0, 1, 2), T(X, O, Vec3{0.5, 0.5, 0}, 1, 0, 3), Contact::Crossing);  // folded flat onto it
  expect_contact(T(O, X, Y, 0, 1, 2), T(X, O, Vec3{3, 3, 0}, 1, 0, 3), Contact::Crossing);      // coplanar, same side
}

TEST(Contact, DuplicatedAndDegenerateTriangles) {
  expect_contact(T(O, X, Y, 0, 1, 2), T(O, X, Y, 0, 1, 2), Contact::Crossing);
  expect_contact(T(O, X, Y, 0, 1, 2), T(Y, X, O, 2, 1, 0), Contact::Crossing);
  reset_contact_stats();
  // A needle (collinear) is degenerate: forbidden and counted.
  EXPECT_EQ(classify_triangles(T(O, X, Y, 0, 1, 2), T(Vec3{5, 5, 5}, Vec3{6, 6, 6}, Vec3{7, 7, 7}, 3, 4, 5)),
            Contact::Crossing);
  EXPECT_EQ(contact_stats().degenerate_input, 1u);
}

TEST(Contact, NeedlesAndCapsThatAreNotDegenerate) {
  // A sliver needle almost on the x axis and a cap almost flat, disjoint.
  const double tiny = std::ldexp(1.0, -40);
  expect_contact(T(O, Vec3{1, 0, 0}, Vec3{0.5, tiny, 0}, 0, 1, 2),
                 T(Vec3{0, 0, tiny}, Vec3{1, 0, tiny}, Vec3{0.5, 0.5, tiny}, 3, 4, 5), Contact::Disjoint);
  expect_contact(T(O, Vec3{1, 0, 0}, Vec3{0.5, tiny, 0}, 0, 1, 2),
                 T(Vec3{0.5, tiny / 2, -1}, Vec3{0.5, tiny / 2, 1}, Vec3{3, 3, 0}, 3, 4, 5), Contact::Crossing);
}

TEST(Contact, ExtremeMagnitudes) {
  for (double s : {1e-300, 1e300}) {
    SCOPED_TRACE(s);
    auto S = [s](Vec3 p) { return s * p; };
    EXPECT_EQ(classify_triangles(T(S(O), S(X), S(Y), 0, 1, 2),
                                 T(S(Vec3{0.25, 0.25, 0}), S(Vec3{0.25, 0.25, 1}), S(Vec3{1, 1, 1}), 3, 4, 5)),
              Contact::Crossing);
    EXPECT_EQ(classify_triangles(T(S(O), S(X), S(Y), 0, 1, 2),
                                 T(S(Vec3{0, 0, 1}), S(Vec3{1, 0, 1}), S(Vec3{0, 1, 1}), 3, 4, 5)),
              Contact::Disjoint);
    EXPECT_EQ(classify_triangles(T(S(O), S(X), S(Y), 0, 1, 2), T(S(X), S(O), S(Vec3{0.5, -1, 0}), 1, 0, 3)),
              Contact::SharedEdge);
  }
}

IndexedFacet Q(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Index i) { return {{a, b, c, d}, {i, i + 1, i + 2, i + 3}}; }

TEST(Contact, QuadsAreTestedWithBothDiagonals) {
  // A non-planar quad: the saddle (0,0,0) (1,0,0) (1,1,h) (0,1,0). A triangle
  // just below the 0-2 diagonal's fold misses triangulation (0,1,2),(0,2,3)
  // but meets (1,2,3),(1,3,0) or the reverse: either way, a crossing.
  const double h = 1;
  IndexedFacet q = Q(O, X, Vec3{1, 1, h}, Y, 0);
  EXPECT_TRUE(facet_is_sound(q));
  // Point on the 1-3 diagonal at its middle is (0.5,0.5,0); the 0-2 diagonal's middle is (0.5,0.5,h/2).
  IndexedFacet probe{{Vec3{0.5, 0.5, 0.25 * h}, Vec3{0.5, 0.5, 0.25 * h} + Vec3{3, 0, 2},
                      Vec3{0.5, 0.5, 0.25 * h} + Vec3{0, 3, 2}, Vec3{}},
                     {10, 11, 12, kNone}};
  EXPECT_TRUE(facets_cross(q, probe));
  // Far away: no contact.
  IndexedFacet far{{Vec3{5, 5, 5}, Vec3{6, 5, 5}, Vec3{5, 6, 5}, Vec3{}}, {10, 11, 12, kNone}};
  EXPECT_FALSE(facets_cross(q, far));
}

TEST(Contact, QuadSoundness) {
  EXPECT_TRUE(facet_is_sound(Q(O, X, Vec3{1, 1, 0}, Y, 0)));
  // Planar but non-convex (a dart): one diagonal folds the quad onto itself.
  EXPECT_FALSE(facet_is_sound(Q(O, Vec3{2, 0, 0}, Vec3{0.5, 0.5, 0}, Vec3{0, 2, 0}, 0)));
  // Three collinear corners: a degenerate triangulation.
  EXPECT_FALSE(facet_is_sound(Q(O, Vec3{1, 0, 0}, Vec3{2, 0, 0}, Vec3{1, 1, 0}, 0)));
}

}  // namespace
}  // namespace hexgap
