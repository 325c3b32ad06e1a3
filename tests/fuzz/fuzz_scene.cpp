// Scene loader: any YAML text loads into a scene or gives a SceneError (file, key, reason).
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    holdwatch::scene::load_scene_text(text, "fuzz.yaml");
  } catch (const holdwatch::scene::SceneError&) {
  }
  return 0;
}
