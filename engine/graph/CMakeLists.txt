# brume_graph: the frame graph (passes, virtual resources, blackboard, history, compile, execute on jobs).
brume_add_library(brume_graph
  SOURCES
    src/blackboard.cpp
    src/compile.cpp
    src/dot_export.cpp
    src/execute.cpp
    src/frame_graph.cpp
    src/graph_error.cpp
    src/resource_usage.cpp
    src/resource_validation.cpp
  DEPS brume_base brume_jobs)
