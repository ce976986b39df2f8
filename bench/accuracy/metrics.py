"""Image error metrics of a render against its reference (docs/accuracy.md).

Both images are the frame buffer's floats (written as EXR, before 8-bit quantisation),
H x W x 3. Values are compared as displayed: clamped to [0, 1], NaN as 0 (what trax-sim's
8-bit writer does), and the non-finite values are counted separately so none hides.
"""
import math

import numpy as np

# The step of an 8-bit channel: a pixel off by more than this shows in a PNG.
BYTE_STEP = 1.0 / 255.0


def displayed(image):
    """The values as shown: NaN -> 0, clamped to [0, 1]."""
    return np.clip(np.nan_to_num(np.asarray(image, dtype=np.float64), nan=0.0,
                                 posinf=1.0, neginf=0.0), 0.0, 1.0)


def rmse(reference, test):
    d = displayed(test) - displayed(reference)
    return float(math.sqrt(np.mean(d * d)))


def psnr(reference, test):
    """Peak signal-to-noise ratio in dB, peak 1: inf for identical images."""
    e = rmse(reference, test)
    return math.inf if e == 0.0 else 20.0 * math.log10(1.0 / e)


def max_abs_error(reference, test):
    return float(np.max(np.abs(displayed(test) - displayed(reference))))


def pixels_off(reference, test, threshold=BYTE_STEP):
    """Pixels with any channel off by more than `threshold`."""
    d = np.abs(displayed(test) - displayed(reference))
    return int(np.count_nonzero(np.max(d, axis=2) > threshold))


def nonfinite_values(image):
    return int(np.count_nonzero(~np.isfinite(np.asarray(image))))


def mean_flip(reference, test):
    """Mean FLIP (NVIDIA's perceptual difference, flip-evaluator package), LDR."""
    import flip_evaluator

    ref = displayed(reference).astype(np.float32)
    tst = displayed(test).astype(np.float32)
    _, mean, _ = flip_evaluator.evaluate(ref, tst, "LDR")
    return float(mean)


def all_metrics(reference, test, with_flip=True):
    if np.shape(reference) != np.shape(test):
        raise ValueError(f"image shapes differ: {np.shape(reference)} and {np.shape(test)}")
    return {
        "rmse": rmse(reference, test),
        "psnr_db": psnr(reference, test),
        "max_abs_error": max_abs_error(reference, test),
        "pixels_off_1_255": pixels_off(reference, test),
        "nonfinite": nonfinite_values(test),
        "mean_flip": mean_flip(reference, test) if with_flip else float("nan"),
    }


def load_image(path):
    """An EXR (or PNG) written by trax-sim or a --host program, as float32 H x W x 3."""
    import flip_evaluator

    image = np.asarray(flip_evaluator.load(str(path)), dtype=np.float32)
    if image.ndim != 3 or image.shape[2] < 3:
        raise ValueError(f"{path}: not an RGB image (shape {image.shape})")
    return image[:, :, :3]
