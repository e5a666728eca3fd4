add_library(pencil_parser
  src/Builtins.cpp
  src/Declarations.cpp
  src/Diagnostics.cpp
  src/Expressions.cpp
  src/FileIO.cpp
  src/Keywords.cpp
  src/Lexer.cpp
  src/Materials.cpp
  src/Normals.cpp
  src/Patterns.cpp
  src/Objects.cpp
  src/Parser.cpp
  src/SceneItems.cpp
  src/SceneJson.cpp
  src/Strings.cpp
  src/Text.cpp
  src/TokenStream.cpp
  src/Transform.cpp
  src/TrueTypeFont.cpp
)
target_include_directories(pencil_parser PUBLIC include PRIVATE src)
target_link_libraries(pencil_parser PUBLIC Eigen3::Eigen)
