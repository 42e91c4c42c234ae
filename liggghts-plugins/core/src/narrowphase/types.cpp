// Contact-type naming and method selection; see idem/narrowphase/types.h.
#include "idem/narrowphase/types.h"

#include <stdexcept>
#include <string>

namespace idem::narrowphase {

ContactType contactTypeOf(Feature i, Feature j) {
  const int a = std::min(static_cast<int>(i), static_cast<int>(j));
  const int b = std::max(static_cast<int>(i), static_cast<int>(j));
  static constexpr ContactType table[3][3] = {
      {ContactType::VertexVertex, ContactType::VertexEdge, ContactType::VertexFace},
      {ContactType::VertexEdge, ContactType::EdgeEdge, ContactType::EdgeFace},
      {ContactType::VertexFace, ContactType::EdgeFace, ContactType::FaceFace}};
  return table[a][b];
}

const char* contactTypeName(ContactType type) {
  switch (type) {
    case ContactType::None:
      return "none";
    case ContactType::VertexVertex:
      return "vertex-vertex";
    case ContactType::VertexEdge:
      return "vertex-edge";
    case ContactType::VertexFace:
      return "vertex-face";
    case ContactType::EdgeEdge:
      return "edge-edge";
    case ContactType::EdgeFace:
      return "edge-face";
    case ContactType::FaceFace:
      return "face-face";
  }
  return "unknown";
}

Method methodFromName(const char* name) {
  const std::string n = name ? name : "";
  if (n == "fast" || n == "gjk") return Method::Fast;
  if (n == "exact" || n == "volume") return Method::Exact;
  throw std::invalid_argument("narrow-phase method '" + n +
                              "' unknown; accepted: fast (gjk), exact (volume)");
}

}  // namespace idem::narrowphase
