// Test models that break the contract in ways libtorch reports with its own exceptions
// (make_test_models.py makes the well-behaved and the shape-breaking ones):
//   only_64_wide.pt   passes the dry run (64 px) but fails (a c10::Error) on other widths;
//   dict_of_lists.pt  returns a dict whose values are lists, not tensors.
// Usage: make_faulty_models OUT_DIR
#include <iostream>
#include <string>

#include <torch/script.h>

namespace {

const char* kMeta = R"({"contract": "explorfm-v1", "backbone": "faulty", "stride": 16, "D": 3,
                        "text_space": "tiny-rgb", "tau_sim": 0.5})";

void save(const std::string& path, const std::string& source) {
  torch::jit::Module m("FaultyExploRFM");
  m.register_attribute("training", c10::BoolType::get(), false);
  m.define(source);
  m.save(path, {{"explorfm.json", kMeta}});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_faulty_models OUT_DIR\n";
    return 2;
  }
  const std::string out = argv[1];
  try {
    save(out + "/only_64_wide.pt", R"(
def forward(self, x):
    b, h, w = x.size(0), x.size(2), x.size(3)
    row = torch.full([64], 0.5).expand([w])
    maps = row.view([1, 1, 1, w]).repeat([b, 1, h, 1])
    return maps, maps, torch.ones([b, 3, h // 16, w // 16])
)");
    save(out + "/dict_of_lists.pt", R"(
def forward(self, x):
    return {"traversability": [1], "frontiers": [1], "text_feats": [1]}
)");
  } catch (const std::exception& e) {
    std::cerr << "make_faulty_models: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
