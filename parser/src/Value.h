#pragma once
// Values of the scene language: what an identifier can hold and what an expression yields.
#include "Token.h"
#include "pencil/parser/Scene.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

namespace pencil::sdl {

// Floats, vectors (2 to 5 components) and colours (5 components: r g b filter transmit).
// POV-Ray promotes a float to every component when it meets a vector.
struct Numeric {
    int size = 1;
    bool colour = false;
    double v[5] = {0, 0, 0, 0, 0};

    static Numeric scalar(double x) {
        Numeric n;
        n.v[0] = x;
        return n;
    }
    static Numeric vector3(const Vec3& p) {
        Numeric n;
        n.size = 3;
        n.v[0] = p.x(), n.v[1] = p.y(), n.v[2] = p.z();
        return n;
    }
    bool isFloat() const { return size == 1; }
    Vec3 vec3() const { return size == 1 ? Vec3::Constant(v[0]) : Vec3(v[0], v[1], v[2]); }
};

// A feature outside the supported set that a declared material used; reported where it is used.
struct Unsupported {
    std::string feature;
    SourceLocation where;
};
using UnsupportedList = std::vector<Unsupported>;

template <class T> struct Item {
    T value;
    UnsupportedList unsupported;
};
using PigmentItem = Item<Pigment>;
using FinishItem = Item<Finish>;
using InteriorItem = Item<Interior>;
using TextureItem = Item<Texture>;
using NormalItem = Item<Normal>;

// A colour_map or pigment_map while the scene is parsed (declarable).
struct BlendMap {
    std::vector<BlendEntry> entries;
    bool pigments = false;
};
using BlendMapItem = Item<BlendMap>;
using SkySphereItem = Item<SkySphere>;

struct MaterialItem {
    std::shared_ptr<const TextureItem> texture;
    std::shared_ptr<const InteriorItem> interior;
};

struct ObjectNode;

struct LightItem {
    LightSource light;
    UnsupportedList unsupported;
    // looks_like { object }: placed with the light (moved to its location, then by the light's
    // transforms), casting no shadows.
    std::shared_ptr<ObjectNode> looksLike;
    Token looksLikeAt;
};

// An object while the scene is being built (materials still optional, children mutable).
struct ObjectNode {
    Object object; // texture/interior/children of `object` are filled in when frozen
    std::shared_ptr<const TextureItem> texture;
    std::shared_ptr<const TextureItem> interiorTexture; // interior_texture { }: seen from inside
    Token interiorTextureAt;
    std::shared_ptr<const InteriorItem> interior;
    std::vector<std::shared_ptr<ObjectNode>> children;
    std::vector<std::shared_ptr<ObjectNode>> clippedBy;
    std::vector<std::shared_ptr<ObjectNode>> boundedBy; // the same nodes as clippedBy when linked
    Token boundedAt;                                     // where bounded_by was written
    UnsupportedList unsupported;
    std::shared_ptr<const LightItem> light; // a light_source used as an object (in CSG)
    int depth = 1; // nesting depth of the CSG tree below and including this node
};

struct MacroDef {
    std::uint32_t name = 0;
    std::vector<std::uint32_t> params;
    std::uint32_t file = 0;
    std::size_t bodyBegin = 0, bodyEnd = 0; // token indices: first body token, the closing #end
    SourceLocation where;
};

struct FunctionDef {
    std::vector<std::uint32_t> params; // interned names (x y z by default)
    std::uint32_t file = 0;
    std::size_t begin = 0, end = 0;    // body tokens, braces excluded
    std::unordered_map<std::uint32_t, Numeric> captures; // identifiers bound at declaration
    int internal = -1;                 // function { internal(N) }: not available here
    std::optional<Transform> transform; // function { transform { ... } }: a vector function
    SourceLocation where;
};

struct ArrayValue;
struct UserFile; // an open #fopen file (FileIO.cpp)

using Value = std::variant<std::monostate, Numeric, std::string, std::shared_ptr<ArrayValue>,
                           std::shared_ptr<const ObjectNode>, std::shared_ptr<const TextureItem>,
                           std::shared_ptr<const PigmentItem>, std::shared_ptr<const FinishItem>,
                           std::shared_ptr<const InteriorItem>, std::shared_ptr<const MaterialItem>,
                           std::shared_ptr<const Camera>, std::shared_ptr<const LightItem>,
                           std::shared_ptr<const Transform>, std::shared_ptr<const FunctionDef>,
                           std::shared_ptr<const MacroDef>, std::shared_ptr<const Unsupported>,
                           std::shared_ptr<const BlendMapItem>, std::shared_ptr<const SkySphereItem>,
                           std::shared_ptr<UserFile>, std::shared_ptr<const NormalItem>>;

struct ArrayValue {
    std::vector<int> dims;
    std::vector<Value> elements; // row-major; monostate = not yet initialised
};

const char* typeName(const Value& v);

// A symbol table entry. Macro parameters passed a bare identifier share the caller's entry.
struct Symbol {
    Value value;
    SourceLocation declaredAt;
    std::string deprecatedMessage; // #declare deprecated [once] "message" Name = ...
    bool deprecated = false;
    bool deprecatedOnce = false;
    bool deprecationShown = false;
};

} // namespace pencil::sdl
