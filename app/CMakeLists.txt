add_executable(pencil main.cpp ParseCommand.cpp ReferenceCommand.cpp RenderCommand.cpp AssembleCommand.cpp CompareCommand.cpp CommandLine.cpp ErrorMap.cpp)
target_link_libraries(pencil PRIVATE pencil_parser pencil_tracer pencil_compare TBB::tbb)
