#!/usr/bin/python3
"""explorfm_lite.inference_form against the training form it replaces: PixelShuffleUp gives
what ConvTranspose2d(k 2, s 2) gives, and the Lite heads in inference form give the trained
heads' outputs, also traced, frozen and at a size the trace did not see. Under ctest it writes
JUnit XML through rosunit (--gtest_output=xml:FILE)."""
import sys
import unittest

import torch
import torch.nn as nn

from wildos_explorfm import explorfm_lite


def taps(h, w, seed=0):
    """Random backbone outputs at stride 4, 8 and 16 of an h x w image (the backbone pads up)."""
    g = torch.Generator().manual_seed(seed)
    return tuple(torch.randn(2, c, -(-h // s), -(-w // s), generator=g)
                 for c, s in ((24, 4), (40, 8), (explorfm_lite.BACKBONE_CHANNELS, 16)))


class Heads(nn.Module):
    def __init__(self):
        super().__init__()
        self.front = explorfm_lite.SkipHead()
        self.lang = explorfm_lite.SkipLanguageHead()

    def forward(self, s4, s8, s16):
        return self.front((s4, s8, s16), (s4.shape[2] * 4, s4.shape[3] * 4)), self.lang((s4, s8, s16))


class InferenceFormTest(unittest.TestCase):
    def assertClose(self, a, b):
        self.assertLess((a - b).abs().max().item(), 1e-5)

    def test_pixel_shuffle_up_is_the_transposed_convolution(self):
        torch.manual_seed(1)
        for c_in, c_out, h, w in ((3, 5, 4, 7), (112, 64, 9, 15)):
            deconv = nn.ConvTranspose2d(c_in, c_out, 2, 2)
            x = torch.randn(2, c_in, h, w)
            with torch.no_grad():
                self.assertClose(explorfm_lite.PixelShuffleUp(deconv)(x), deconv(x))

    def test_every_transposed_convolution_of_the_heads_is_replaced(self):
        heads = explorfm_lite.inference_form(Heads())
        self.assertFalse(any(isinstance(m, nn.ConvTranspose2d) for m in heads.modules()))
        self.assertEqual(sum(isinstance(m, explorfm_lite.PixelShuffleUp) for m in heads.modules()), 6)

    def test_the_traced_frozen_heads_give_the_trained_outputs_at_any_size(self):
        torch.manual_seed(2)
        trained = Heads().eval()
        with torch.no_grad():
            fast = torch.jit.freeze(torch.jit.trace(explorfm_lite.inference_form(trained), taps(144, 256)))
            for h, w in ((144, 256), (270, 480)):
                for a, b in zip(fast(*taps(h, w, seed=3)), trained(*taps(h, w, seed=3))):
                    self.assertEqual(a.shape, b.shape)
                    self.assertClose(a, b)


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos_explorfm", "test_inference_form", InferenceFormTest)
    else:
        unittest.main()
