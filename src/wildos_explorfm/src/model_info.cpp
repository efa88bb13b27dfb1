#include <nlohmann/json.hpp>

#include "wildos_explorfm/explorfm.h"

namespace wildos_explorfm {

ModelInfo parseModelInfo(const std::string& json, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw ExploRFMError(source + ": metadata explorfm.json is not JSON (" + e.what() + ")");
  }
  ModelInfo info;
  try {
    info.contract = j.value("contract", std::string("explorfm-v1"));
    info.backbone = j.at("backbone").get<std::string>();
    info.stride = j.at("stride").get<int>();
    info.text_dim = j.at("D").get<int>();
    info.text_space = j.at("text_space").get<std::string>();
    info.tau_sim = j.at("tau_sim").get<float>();
    info.trained_names = j.value("trained_names", std::vector<std::string>{});
  } catch (const nlohmann::json::exception& e) {
    throw ExploRFMError(source + ": metadata explorfm.json lacks a field of the contract "
                        "(backbone, stride, D, text_space, tau_sim): " + e.what());
  }
  if (info.contract != "explorfm-v1")
    throw ExploRFMError(source + ": model contract '" + info.contract + "', this build reads explorfm-v1");
  if (info.stride <= 0 || info.text_dim <= 0 || info.text_space.empty())
    throw ExploRFMError(source + ": metadata needs stride > 0, D > 0 and a text_space name");
  return info;
}

}  // namespace wildos_explorfm
