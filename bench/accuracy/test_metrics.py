#!/usr/bin/env python3
"""Checks the sweep's image metrics on images whose errors are known (ctest accuracy-metrics)."""
import math
import sys
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import metrics  # noqa: E402


def gradient(h=24, w=32):
    y, x = np.mgrid[0:h, 0:w]
    return np.stack([x / (w - 1), y / (h - 1), 0.5 + 0.25 * np.sin(x + y)], axis=2).astype(
        np.float32)


class Metrics(unittest.TestCase):
    def test_identical_images(self):
        image = gradient()
        m = metrics.all_metrics(image, image.copy())
        self.assertEqual(m["rmse"], 0.0)
        self.assertEqual(m["psnr_db"], math.inf)
        self.assertEqual(m["max_abs_error"], 0.0)
        self.assertEqual(m["pixels_off_1_255"], 0)
        self.assertEqual(m["nonfinite"], 0)
        self.assertEqual(m["mean_flip"], 0.0)

    def test_uniform_offset(self):
        # Every value 0.25 +- 0.01: RMSE 0.01, PSNR 20 log10(1 / 0.01) = 40 dB.
        reference = np.full((10, 10, 3), 0.25, np.float32)
        test = reference + np.float32(0.01)
        m = metrics.all_metrics(reference, test)
        self.assertAlmostEqual(m["rmse"], 0.01, places=6)
        self.assertAlmostEqual(m["psnr_db"], 40.0, places=4)
        self.assertAlmostEqual(m["max_abs_error"], 0.01, places=6)
        self.assertEqual(m["pixels_off_1_255"], 100)  # 0.01 > 1/255
        self.assertGreater(m["mean_flip"], 0.0)

    def test_one_channel_of_one_pixel(self):
        # One value off by 0.5 in 10 x 10 x 3: MSE 0.25 / 300, PSNR 10 log10(1200).
        reference = np.zeros((10, 10, 3), np.float32)
        test = reference.copy()
        test[3, 4, 1] = 0.5
        m = metrics.all_metrics(reference, test, with_flip=False)
        self.assertAlmostEqual(m["psnr_db"], 10 * math.log10(1200.0), places=4)
        self.assertAlmostEqual(m["max_abs_error"], 0.5)
        self.assertEqual(m["pixels_off_1_255"], 1)

    def test_threshold_is_strict(self):
        # Exactly 1/255 is a byte step, not "more than" one.
        reference = np.zeros((2, 2, 3))
        test = reference.copy()
        test[0, 0, 0] = metrics.BYTE_STEP
        test[1, 1, 2] = metrics.BYTE_STEP * 1.01
        self.assertEqual(metrics.pixels_off(reference, test), 1)

    def test_displayed_values(self):
        # Values are compared as shown: clamped to [0, 1], NaN as 0; non-finite ones counted.
        reference = np.zeros((1, 3, 3), np.float32)
        test = np.array([[[2.0, -1.0, 0.0], [np.nan, 0, 0], [np.inf, 0, 0]]], np.float32)
        m = metrics.all_metrics(reference, test, with_flip=False)
        self.assertEqual(m["nonfinite"], 2)
        self.assertAlmostEqual(m["max_abs_error"], 1.0)
        self.assertAlmostEqual(m["rmse"], math.sqrt(2.0 / 9.0), places=6)

    def test_shapes_must_agree(self):
        with self.assertRaises(ValueError):
            metrics.all_metrics(np.zeros((2, 2, 3)), np.zeros((2, 3, 3)))


if __name__ == "__main__":
    unittest.main()
