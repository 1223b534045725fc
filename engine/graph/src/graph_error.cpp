// Names and meanings of the frame graph's error codes, from the one catalogue macro.
#include "brume/graph/graph_error.hpp"

namespace brume::graph {

std::string_view graph_error_name(int c) {
  switch (c) {
#define BRUME_GRAPH_ERROR_NAME(name, value, meaning) \
  case value:                                        \
    return #name;
    BRUME_GRAPH_ERRORS(BRUME_GRAPH_ERROR_NAME)
#undef BRUME_GRAPH_ERROR_NAME
    default:
      return "unknown";
  }
}

std::string_view graph_error_meaning(int c) {
  switch (c) {
#define BRUME_GRAPH_ERROR_MEANING(name, value, meaning) \
  case value:                                           \
    return meaning;
    BRUME_GRAPH_ERRORS(BRUME_GRAPH_ERROR_MEANING)
#undef BRUME_GRAPH_ERROR_MEANING
    default:
      return "not a frame graph error code";
  }
}

}  // namespace brume::graph
