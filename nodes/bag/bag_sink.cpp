#include "nodes/bag/bag_sink.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace holdwatch::nodes::bag {

void BagSink::write(const std::string& topic, const AnyMessage& m) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, SceneText>) {
          writeScene(v.text);
        } else {
          write(topic, v);
        }
      },
      m);
}

std::string partialPath(const std::string& path) {
  return path + ".partial";
}

void commitFile(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const int err = errno;
    throw BagError(to + ": cannot move the finished file into place: " + std::strerror(err));
  }
}

void removeQuietly(const std::string& path) {
  std::remove(path.c_str());
}

}  // namespace holdwatch::nodes::bag
