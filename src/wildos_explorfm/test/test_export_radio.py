#!/usr/bin/python3
"""export_radio.py on a small random ViT of C-RADIO-v3-B's shape (tiny_radio.py): the same code path as the
real model except RADIO itself. Plain unittest on Debian's python3-torch; under ctest it writes JUnit XML
through rosunit (--gtest_output=xml:FILE)."""
import json
import os
import sys
import tempfile
import unittest

import torch

from wildos_explorfm import export_radio
from wildos_explorfm import tiny_radio
from wildos_explorfm.explorfm_lite import Head

H, W, D = 64, 96, 1152


class RunsCode:
    """Unpickled in full, it creates a file: what a hostile checkpoint could do with any code."""

    def __init__(self, path):
        self.path = path

    def __reduce__(self):
        return (open, (self.path, "w"))


class ExportRadioTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        torch.set_num_threads(1)
        cls.tmp = tempfile.TemporaryDirectory()
        cls.paths = tiny_radio.make_fixture(cls.tmp.name)
        cls.out, cls.table = cls.file("model.pt"), cls.file("table.json")
        cls.eager = cls.load_and_export(cls.out, cls.table)  # the wrapper as export() left it (patched)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    @classmethod
    def file(cls, name):
        return os.path.join(cls.tmp.name, name)

    @classmethod
    def load_and_export(cls, out, table, trav=None, **kw):
        radio, adaptor, cond = export_radio.split_radio(
            tiny_radio.radio_model(cls.paths["checkpoint"], adaptor_names=[tiny_radio.ADAPTOR]), tiny_radio.ADAPTOR)
        return export_radio.export(radio, adaptor, cond, trav or cls.paths["trav"], cls.paths["front"],
                                   ["orange flag", "water tank"], H, W, out, table, tiny_radio.ADAPTOR,
                                   backbone="tiny-radio-vit", **kw)[0]

    def test_the_reloaded_file_keeps_the_contract(self):
        extra = {"explorfm.json": ""}
        model = torch.jit.load(self.out, _extra_files=extra)
        self.assertEqual(json.loads(extra["explorfm.json"]),
                         {"contract": "explorfm-v1", "backbone": "tiny-radio-vit", "stride": 16, "D": D,
                          "text_space": tiny_radio.ADAPTOR, "tau_sim": 0.09})
        with torch.no_grad():
            for b, h, w in ((3, H, W), (1, H, W), (2, 48, 80)):
                t, f, feats = model(torch.rand(b, 3, h, w))
                self.assertEqual(tuple(t.shape), (b, 1, h, w))
                self.assertEqual(tuple(f.shape), (b, 1, h, w))
                self.assertEqual(tuple(feats.shape), (b, D, H // 16, W // 16))  # the ViT runs at the traced size
                for m in (t, f):
                    self.assertGreaterEqual(m.min().item(), 0.0)
                    self.assertLessEqual(m.max().item(), 1.0)

    def test_eager_and_reloaded_give_the_same_outputs(self):
        x = export_radio.reference_input(3, H, W)
        model = torch.jit.load(self.out)
        with torch.no_grad():
            for a, b in zip(self.eager(x), model(x)):
                self.assertTrue(torch.allclose(a, b, atol=1e-5, rtol=0), (a - b).abs().max().item())

    def test_every_attention_is_explicit_and_no_sdpa_is_traced(self):
        attn = [m for m in self.eager.modules() if isinstance(m, tiny_radio.Attention)]
        self.assertEqual(len(attn), tiny_radio.ARGS["depth"])
        for m in attn:
            self.assertIs(m.forward.__func__, export_radio.explicit_attention)
        self.assertNotIn("scaled_dot_product", str(torch.jit.load(self.out).inlined_graph))
        self.assertNotIn("text_model", " ".join(n for n, _ in torch.jit.load(self.out).named_parameters()))

    def test_explicit_attention_equals_the_modules_own(self):
        torch.manual_seed(1)
        m, x = tiny_radio.Attention(32, 2).eval(), torch.randn(2, 27, 32)
        with torch.no_grad():
            want = m(x)
            self.assertEqual(export_radio.patch_attention(m), 1)
            self.assertTrue(torch.allclose(m(x), want, atol=1e-6))

    def test_refuses_a_graph_with_sdpa(self):
        with self.assertRaisesRegex(export_radio.ExportError, "scaled_dot_product_attention.*libtorch 1.13"):
            export_radio.refuse_unsupported_ops("%5 : Tensor = aten::scaled_dot_product_attention(%q, %k, %v)")
        export_radio.refuse_unsupported_ops("%5 : Tensor = aten::softmax(%4, %3, %2)")

    def test_refuses_attention_with_parameters_it_would_ignore(self):
        m = tiny_radio.Attention(32, 2)
        m.q_bias = torch.nn.Parameter(torch.zeros(32))
        with self.assertRaisesRegex(export_radio.ExportError, r"own parameters \['q_bias'\]"):
            export_radio.patch_attention(m)

    def test_refuses_a_head_checkpoint_with_other_keys(self):
        sd = {k.replace("blocks.", "decoder."): v for k, v in Head(32, tiny_radio.HEAD_WIDTHS).state_dict().items()}
        torch.save(sd, self.file("renamed_head.pth"))
        with self.assertRaises(export_radio.ExportError) as e:
            export_radio.load_head(self.file("renamed_head.pth"), 32)
        msg = str(e.exception)
        self.assertIn("renamed_head.pth: not a head of the paper's shape", msg)
        self.assertIn("missing keys: blocks.0.bias, blocks.0.weight", msg)
        self.assertIn("unexpected keys: decoder.0.bias, decoder.0.weight", msg)
        with self.assertRaisesRegex(export_radio.ExportError, r"wrong shapes: blocks.0.weight \(32, 8, 2, 2\), "
                                                              r"wanted \(768, 8, 2, 2\)"):
            export_radio.load_head(self.paths["trav"], 768)  # heads of another backbone
        self.assertFalse(os.path.exists(self.file("never.pt")))
        with self.assertRaises(export_radio.ExportError):
            self.load_and_export(self.file("never.pt"), self.file("never.json"), trav=self.file("renamed_head.pth"))
        self.assertFalse(os.path.exists(self.file("never.pt")) or os.path.exists(self.file("never.json")))

    def test_refuses_a_head_file_that_would_run_code(self):
        marker = self.file("ran")
        torch.save({"blocks.0.weight": torch.zeros(1), "payload": RunsCode(marker)}, self.file("evil_head.pth"))
        with self.assertRaisesRegex(export_radio.ExportError, "not a plain state dict"):
            export_radio.load_head(self.file("evil_head.pth"), 32)
        self.assertFalse(os.path.exists(marker), "unpickling the head file ran its code")

    def test_refuses_an_adaptor_of_another_dimension(self):
        with self.assertRaisesRegex(export_radio.ExportError, "D = 1152 .* expected 768"):
            self.load_and_export(self.file("d.pt"), self.file("d.json"), expect_dim=768)
        self.assertFalse(os.path.exists(self.file("d.pt")) or os.path.exists(self.file("d.pt.part")))

    def test_the_table_has_the_format_the_cpp_encoder_reads(self):
        with open(self.table) as f:
            t = json.load(f)
        self.assertEqual(sorted(t), ["D", "phrases", "text_space"])
        self.assertEqual((t["text_space"], t["D"]), (tiny_radio.ADAPTOR, D))
        self.assertEqual(list(t["phrases"]), ["orange flag", "water tank"])
        for v in t["phrases"].values():
            self.assertEqual(len(v), D)
            self.assertAlmostEqual(sum(x * x for x in v), 1.0, places=4)

    def test_queries_from_the_command_line_and_a_file(self):
        with open(self.file("queries.txt"), "w") as f:
            f.write("# goals\nred car\n\norange flag\n")
        self.assertEqual(export_radio.read_queries(" orange flag, water tank,,", self.file("queries.txt")),
                         ["orange flag", "water tank", "red car"])
        self.assertIn("orange flag", export_radio.read_queries("", None))  # the simulator's names

    def test_the_command_line_through_torch_hub_and_another_interpreter(self):
        out, table = self.file("cli.pt"), self.file("cli.json")
        export_radio.main(tiny_radio.export_argv(self.paths, out, table) + ["--verify-python", sys.executable])
        with open(table) as f:
            self.assertEqual(len(json.load(f)["phrases"]), 3)
        self.assertEqual(tuple(torch.jit.load(out)(torch.rand(1, 3, H, W))[2].shape), (1, D, 4, 6))
        with self.assertRaisesRegex(ValueError, "Known names"):
            export_radio.load_radio(self.paths["repo"], self.paths["checkpoint"], "siglip2-nonexistent")


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos_explorfm", "test_export_radio", ExportRadioTest)
    else:
        unittest.main()
