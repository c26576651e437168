#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""meshseg_core, the numpy-only module: results that can be checked without
VTK (invariants of the labels, re-cuts equal to runs, the cleaning mapped
back to the input, geodesic and curvature against their exact values), the
input types it reads, bad input and options, the progress callback and
stopping from it.

usage: TestCoreModule.py DATA_DIR (meshseg_core on PYTHONPATH)
"""
import os
import sys
import threading
import unittest

import numpy

import meshseg_core
from meshes import grid, icosphere, read_off

DATA = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "Data")
ANIMAL = read_off(os.path.join(DATA, "animal.off"))


def first_occurrence_order(points, faces):
    """The mesh with its points renumbered in order of first use by the faces
    (the numbering CleanMesh gives a triangle soup)."""
    order, new = [], {}
    for v in faces.ravel():
        if v not in new:
            new[v] = len(order)
            order.append(v)
    return points[order], numpy.vectorize(new.get)(faces)


class Segment(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.points, cls.faces = ANIMAL
        cls.result = meshseg_core.segment(cls.points, cls.faces)

    def test_labels_are_one_per_face_and_contiguous(self):
        labels = self.result.labels
        self.assertEqual(labels.dtype, numpy.int64)
        self.assertEqual(labels.shape, (self.faces.shape[0],))
        k = self.result.number_of_segments
        self.assertGreaterEqual(k, 2)
        self.assertEqual(sorted(set(labels.tolist())), list(range(k)))
        self.assertEqual(self.result.stats["segments"], k)
        self.assertEqual(self.result.stats["faces"], self.faces.shape[0])

    def test_seeds_are_input_vertices(self):
        seeds = self.result.seeds
        self.assertEqual(seeds.dtype, numpy.int64)
        self.assertGreater(seeds.size, 0)
        self.assertTrue(numpy.all((seeds >= 0) & (seeds < self.points.shape[0])))
        self.assertEqual(len(self.result.seed_roles), seeds.size)

    def test_hierarchy_cuts_the_fine_segments(self):
        # Unrefined, at an exact count, a cut is the fine segments joined by
        # the first merges_used merges.
        r = meshseg_core.segment(self.points, self.faces, number_of_segments=3, boundary_refinement_rings=0)
        self.assertEqual(r.merges.shape, (r.merge_scores.size, 2))
        self.assertGreaterEqual(r.merges.shape[0], r.merges_used)
        parent = list(range(int(r.fine_labels.max()) + 1))

        def root(a):
            while parent[a] != a:
                a = parent[a]
            return a

        for into, joined in r.merges[:r.merges_used]:
            parent[root(int(joined))] = root(int(into))
        joined = numpy.array([root(int(f)) for f in r.fine_labels])
        pairs = set(zip(joined.tolist(), r.labels.tolist()))
        self.assertEqual(len(pairs), len(set(joined.tolist())))
        self.assertEqual(len(pairs), r.number_of_segments)

    def test_recut_equals_a_run_with_that_count(self):
        for k in (2, 4, 6):
            cut = meshseg_core.recut(self.result, k)
            self.assertEqual(cut.number_of_segments, k)
            run = meshseg_core.segment(self.points, self.faces, number_of_segments=k)
            numpy.testing.assert_array_equal(cut.labels, run.labels)
        numpy.testing.assert_array_equal(self.result.recut(0).labels, self.result.labels)

    def test_input_types_give_the_same_labels(self):
        variants = [
            (self.points.astype(numpy.float32).astype(numpy.float64), self.faces.astype(numpy.int32)),
            (numpy.asfortranarray(self.points), self.faces[:, :]),
            (self.points.tolist(), self.faces.tolist()),
        ]
        for points, faces in variants:
            numpy.testing.assert_array_equal(meshseg_core.segment(points, faces).labels, self.result.labels)
        # float32 is read as it is: the same labels as its float64 copy.
        p32 = self.points.astype(numpy.float32)
        numpy.testing.assert_array_equal(meshseg_core.segment(p32, self.faces).labels,
                                         meshseg_core.segment(p32.astype(numpy.float64), self.faces).labels)

    def test_cleaning_maps_back_to_the_input(self):
        # A triangle soup: every face with its own three points.
        soup_points = self.points[self.faces.ravel()]
        soup_faces = numpy.arange(soup_points.shape[0]).reshape(-1, 3)
        soup = meshseg_core.segment(soup_points, soup_faces)
        self.assertEqual(soup.stats["merged_points"], soup_points.shape[0] - self.points.shape[0])
        renumbered = meshseg_core.segment(*first_occurrence_order(self.points, self.faces))
        numpy.testing.assert_array_equal(soup.labels, renumbered.labels)
        # A degenerate face (a vertex twice) and a repeated face are left out
        # and take the label of a face they touch.
        extra = numpy.vstack([self.faces, [self.faces[0, 0], self.faces[0, 0], self.faces[0, 1]], self.faces[5]])
        dirty = meshseg_core.segment(self.points, extra)
        self.assertEqual(dirty.stats["removed_faces"], 2)
        numpy.testing.assert_array_equal(dirty.labels[:-2], self.result.labels)
        self.assertEqual(dirty.labels[-1], self.result.labels[5])

    def test_given_seeds(self):
        seeds = [int(self.result.seeds[0]), int(self.result.seeds[1])]
        r = meshseg_core.segment(self.points, self.faces, seed_ids=seeds)
        self.assertEqual(r.seeds.tolist(), seeds)
        self.assertEqual(r.seed_roles, ["user", "user"])
        self.assertEqual(r.stats["candidates"], 0)

    def test_options_change_the_result(self):
        r = meshseg_core.segment(self.points, self.faces, number_of_segments=3, geodesic_method="dijkstra",
                                 paper=True)
        self.assertEqual(r.number_of_segments, 3)


class BadInput(unittest.TestCase):
    points, faces = icosphere(1)

    def raises(self, error, *args, **options):
        with self.assertRaises(error) as caught:
            meshseg_core.segment(*args, **options)
        self.assertTrue(str(caught.exception))
        return str(caught.exception)

    def test_meshes(self):
        p, f = self.points, self.faces
        self.assertIn("(n, 3)", self.raises(ValueError, p[:, :2], f))
        self.assertIn("(m, 3)", self.raises(ValueError, p, f[:, :2]))
        self.assertIn("no faces", self.raises(ValueError, p, f[:0]))
        self.assertIn("no points", self.raises(ValueError, p[:0], f))
        self.assertIn("integer", self.raises(ValueError, p, f.astype(float)))
        self.assertIn("outside", self.raises(ValueError, p, f + 1000))
        self.assertIn("outside", self.raises(ValueError, p, -f - 1))
        self.raises(ValueError, p.astype(str), f)
        nan = p.copy()
        nan[3, 1] = numpy.nan
        self.assertIn("NaN", self.raises(ValueError, nan, f))
        flat = numpy.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.0]])
        self.assertIn("degenerate", self.raises(ValueError, flat, [[0, 1, 2]]))

    def test_options(self):
        p, f = self.points, self.faces
        self.raises(TypeError, p, f, number_of_segmentz=3)
        for name, value in [("number_of_segments", -1), ("number_of_segments", 10001), ("number_of_rings", 9),
                            ("merge_concavity_threshold", 3.3), ("radius_factor", -0.1), ("smoothing_iterations", -2),
                            ("geodesic_method", "fast"), ("geodesic_method", 3), ("number_of_segments", 2.5),
                            ("number_of_segments", True), ("fit_linear_terms", 2), ("convexity_test", "concave"),
                            ("seed_ids", [10 ** 6]), ("maximum_number_of_seeds", 0)]:
            self.assertIn(name, self.raises(ValueError, p, f, **{name: value}), name)
        self.assertIn("paper", meshseg_core.segment_option_names())
        self.assertIn("merge_concavity_threshold", meshseg_core.segment_option_names())
        result = meshseg_core.segment(p, f)
        self.assertRaises(ValueError, result.recut, -1)
        self.assertRaises(TypeError, meshseg_core.segment, p, f, progress=3)


class Progress(unittest.TestCase):
    points, faces = icosphere(3)

    def test_fractions_rise_to_one(self):
        seen = []
        meshseg_core.segment(self.points, self.faces, progress=seen.append)
        self.assertGreater(len(seen), 2)
        self.assertEqual(seen[0], 0.0)
        self.assertEqual(seen[-1], 1.0)
        self.assertTrue(all(0.0 <= a <= b <= 1.0 for a, b in zip(seen, seen[1:])), seen)

    def test_a_raising_callback_stops_the_run(self):
        def interrupt(fraction):
            if fraction > 0.1:
                raise KeyboardInterrupt  # what Ctrl-C raises from the signal check

        self.assertRaises(KeyboardInterrupt, meshseg_core.segment, self.points, self.faces, progress=interrupt)
        calls = []

        def fail(fraction):
            calls.append(fraction)
            raise RuntimeError("stop here")

        with self.assertRaisesRegex(RuntimeError, "stop here"):
            meshseg_core.geodesic(self.points, self.faces, [0], method="heat", progress=fail)
        self.assertEqual(len(calls), 1)  # nothing is reported after the stop
        self.assertRaises(KeyboardInterrupt, meshseg_core.curvature, self.points, self.faces,
                          progress=lambda f: (_ for _ in ()).throw(KeyboardInterrupt))
        # The module is usable afterwards.
        self.assertEqual(meshseg_core.segment(self.points, self.faces).labels.size, self.faces.shape[0])

    def test_other_threads_run_meanwhile(self):
        # Without the GIL, a Python thread runs while the core computes.
        ticks = []
        done = threading.Event()

        def count():
            while not done.is_set():
                ticks.append(1)

        counter = threading.Thread(target=count)
        counter.start()
        try:
            meshseg_core.segment(self.points, self.faces, geodesic_method="exact", feature_point_mode="all")
        finally:
            done.set()
            counter.join()
        self.assertGreater(len(ticks), 1000)


class Geometry(unittest.TestCase):
    def test_geodesic_on_a_plane_is_the_straight_distance(self):
        points, faces = grid(20)
        straight = numpy.linalg.norm(points - points[0], axis=1)
        exact = meshseg_core.geodesic(points, faces, [0], method="exact")
        numpy.testing.assert_allclose(exact, straight, atol=1e-9)
        heat = meshseg_core.geodesic(points, faces, 0, method="heat")
        self.assertLess(numpy.max(numpy.abs(heat - straight)), 0.05)
        dijkstra = meshseg_core.geodesic(points, faces, [0], method="dijkstra")
        self.assertTrue(numpy.all(dijkstra >= straight - 1e-12))
        capped = meshseg_core.geodesic(points, faces, [0], method="exact", max_distance=0.5)
        self.assertTrue(numpy.all(numpy.isinf(capped[straight > 0.5 + 1e-9])))
        self.assertRaises(ValueError, meshseg_core.geodesic, points, faces, [], method="exact")
        self.assertRaises(ValueError, meshseg_core.geodesic, points, faces, [0], method="euclid")
        self.assertRaises(ValueError, meshseg_core.geodesic, points, faces, [10 ** 6])

    def test_geodesic_on_a_sphere(self):
        points, faces = icosphere(4, radius=2.0)
        d = meshseg_core.geodesic(points, faces, [0], method="exact")
        arc = 2.0 * numpy.arccos(numpy.clip(points @ points[0] / 4.0, -1.0, 1.0))
        self.assertLess(numpy.max(numpy.abs(d - arc)), 0.02 * numpy.pi * 2.0)

    def test_curvature_of_a_sphere(self):
        points, faces = icosphere(4, radius=2.0)
        c = meshseg_core.curvature(points, faces)
        numpy.testing.assert_allclose(c["mean"], 0.5, rtol=0.02)
        numpy.testing.assert_allclose(c["gauss"], 0.25, rtol=0.04)
        numpy.testing.assert_allclose(c["shape_index"], 1.0, atol=1e-3)
        self.assertEqual(c["min_direction"].shape, (points.shape[0], 3))
        # Merged duplicates get the value of the point they were merged into.
        doubled = numpy.vstack([points, points[:1]])
        faces2 = faces.copy()
        faces2[faces2 == 0] = points.shape[0]
        c2 = meshseg_core.curvature(doubled, faces2)
        numpy.testing.assert_allclose(c2["mean"][:-1], c["mean"])
        self.assertEqual(c2["mean"][-1], c["mean"][0])
        self.assertRaises(ValueError, meshseg_core.curvature, points, faces, number_of_rings=0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
