#pragma once
// The interpreter of the scene language. Directives (#declare, #if, #while, #macro, ...) are
// executed inside the token fetch, as POV-Ray does, so they may appear anywhere between tokens;
// but loops and macro calls jump within the cached token vectors instead of re-reading text.
#include "SourceCache.h"
#include "SymbolPool.h"
#include "SymbolTable.h"
#include "Value.h"

#include "pencil/parser/Parser.h"

#include <chrono>
#include <ostream>
#include <set>
#include <unordered_map>

namespace pencil::sdl {

// Applies a transform after everything the object already has (copied first if shared).
void transformObject(std::shared_ptr<ObjectNode>& node, const Transform& t);

class Interpreter {
public:
    explicit Interpreter(const ParseOptions& options);
    Scene run(std::uint32_t mainFile);
    SourceCache& sources() { return sources_; }
    [[noreturn]] void lexFailure(const LexError& e);

    // ---- token stream (TokenStream.cpp) ----
    Token next();                  // the next token after executing directives and expanding macros
    void unget(const Token& t);    // push back a token obtained from next()
    const Token& lookahead();      // what next() would return, without running side effects
    bool accept(Punct p);          // consume p if it comes next
    bool acceptKeyword(Keyword k); // consume k if it comes next
    Token expect(Punct p, const char* context);
    // expect(p, "after", kw): the message ("'{' after 'sphere'") is only built on failure.
    Token expect(Punct p, const char* phrase, const Token& subject);

    // ---- diagnostics (Diagnostics.cpp) ----
    SourceLocation locationOf(const Token& t) const;
    std::string describe(const Token& t) const; // "'sphere'", "number 3", "end of file"
    const std::string& spelling(const Token& t) const { return interner_.name(t.symbol); }
    [[noreturn]] void error(const Token& at, const std::string& message);
    [[noreturn]] void error(const SourceLocation& at, const std::string& message);
    void warning(const Token& at, const std::string& message);
    void warning(const SourceLocation& at, const std::string& message);
    // A warning shown once per parse whatever its location ("bounded_by is ignored").
    void warnOnce(const Token& at, const std::string& message);
    [[noreturn]] void unexpected(const Token& t, const char* expected);
    [[noreturn]] void unclosed(const Token& end, const Token& keyword, const Token& brace);
    void unsupported(const Token& at, const std::string& feature); // error, or warning when skipping
    std::string suggestIdentifier(const std::string& name) const; // a declared name or a keyword
    std::string callChain() const; // "  included from F:L:C" lines, innermost first

    // ---- symbols ----
    std::shared_ptr<Symbol> lookup(std::uint32_t name) const;
    // The innermost binding, without taking a share of it: valid until the next change of
    // the tables (a declaration, a macro call or its end).
    Symbol* findSymbol(std::uint32_t name) const {
        const std::shared_ptr<Symbol>* s = scopes_.find(name);
        return s ? s->get() : nullptr;
    }
    // The binding itself (errors for undeclared or unsupported identifiers); the same validity.
    const std::shared_ptr<Symbol>& lookupChecked(const Token& ident);
    Value valueOf(const Token& ident); // the identifier's value; array elements indexed by [..]
    // Reads "[i][j]..." for every dimension of the array named by `name`; returns the flat index.
    // `chained`: a further '[' may index an element that is itself an array (arrayElement),
    // else it is an error.
    std::size_t parseArrayIndex(const Token& name, const ArrayValue& a, bool chained = false);
    // The element A[i]...[j]... names, descending into elements that are arrays (A[1][0]): the
    // innermost array (held) and the index in it.
    struct ElementRef {
        std::shared_ptr<ArrayValue> array;
        std::size_t index = 0;
    };
    ElementRef elementAt(const Token& name, std::shared_ptr<ArrayValue> a);
    const Value& arrayElement(const Token& name, std::shared_ptr<ArrayValue> a); // an initialised element
    void declare(std::uint32_t name, Value value, bool local, const Token& at);

    // ---- expressions (Expressions.cpp, Builtins.cpp, Strings.cpp) ----
    Numeric parseNumeric();        // a float/vector/colour at POV-Ray's parameter level (+ - and tighter)
    Numeric parseExpression();     // the full grammar (?:, & |, comparisons)
    double parseFloat();
    // A float used as an integer (sizes, indices, widths): finite and within +-2^53, truncated.
    long long checkedInteger(double v, const Token& at);
    long long parseInteger();
    Vec3 parseVector3();
    Colour parseColour();          // colour keywords, expressions, component modifiers
    void parseComponentModifiers(Numeric& colour); // "red 1 filter 0.5" ...: components 0 to 4
    std::string parseString();
    std::string parseStringAfter(const Token& first);
    Value parseRValue(bool allowObjects = true); // any value (for #declare and macro arguments)
    bool isStringStart(const Token& t);
    bool nameDefined(const Token& name); // #ifdef's and defined()'s test, indices read raw

    // ---- scene items (SceneItems.cpp, Objects.cpp, Materials.cpp) ----
    std::shared_ptr<ObjectNode> parseObject(const Token& keyword);
    TextShape parseTextShape(const Token& kw, ObjectNode& node); // text { ttf "font", "string", depth, <offset> ... (Text.cpp)
    bool isObjectStart(const Token& t);
    std::shared_ptr<const TextureItem> parseTexture(const Token& kw);
    std::shared_ptr<const PigmentItem> parsePigment(const Token& kw);
    // ---- patterns (Patterns.cpp) ----
    // The items of a pigment body up to `close` ('}' or, in a pigment_map entry, ']').
    void parsePigmentBody(const Token& kw, const Token& open, Punct close, PigmentItem& p);
    bool parsePatternItem(const Token& t, PigmentItem& p); // a pattern keyword or modifier
    void finishPigment(Pigment& p);                         // POV-Ray's default map (Post_Pigment)
    std::shared_ptr<const BlendMapItem> parseColourMap(const Token& kw);
    std::shared_ptr<const BlendMapItem> parsePigmentMap(const Token& kw, bool average = false);
    std::shared_ptr<const SkySphereItem> parseSkySphereItem(const Token& kw);
    void parseSkySphere(const Token& kw);                   // the scene's sky_sphere
    // ---- normals (Normals.cpp) ----
    // normal { }: `start` is the normal it modifies (a texture's own), else the default's.
    std::shared_ptr<const NormalItem> parseNormal(const Token& kw, const Normal* start);
    void parseNormalBody(const Token& kw, const Token& open, Punct close, NormalItem& item);
    // normal { } written in a texture, on an object or in #default: changes tex's normal.
    void parseNormalInto(const Token& kw, TextureItem& tex);
    // finish { }: `start` is the finish it modifies (a texture's own: POV-Ray's Parse_Finish
    // changes the texture's finish in place), else the default texture's.
    std::shared_ptr<const FinishItem> parseFinish(const Token& kw, const Finish* start = nullptr);
    std::shared_ptr<const InteriorItem> parseInterior(const Token& kw);
    std::shared_ptr<const MaterialItem> parseMaterial(const Token& kw);
    std::shared_ptr<const Camera> parseCamera(const Token& kw);
    std::shared_ptr<const LightItem> parseLight(const Token& kw);
    std::shared_ptr<const Transform> parseTransformBlock(const Token& kw);
    bool parseTransformModifier(const Token& t, Transform& out); // translate/rotate/scale/matrix/transform
    void skipBlock(const Token& open);      // skip a balanced { } block (directives still run)
    // The rest of a body left out: to its '}' or, in a map entry, to the entry's ']'.
    void skipBodyRest(const Token& kw, const Token& open, Punct close);
    void skipUnsupportedItem(const Token& kw); // keyword [args] { ... }

    // Bounds the C++ recursion of nested expressions, objects and values, so that hostile
    // input ("((((..." a million deep) gets a located error instead of a stack overflow.
    class NestingGuard {
    public:
        NestingGuard(Interpreter& in, const Token& at) : in_(in) {
            if (++in_.nesting_ > kMaxNesting)
                in_.error(at, "nested deeper than " + std::to_string(kMaxNesting) + " levels");
        }
        ~NestingGuard() { --in_.nesting_; }
        NestingGuard(const NestingGuard&) = delete;
        NestingGuard& operator=(const NestingGuard&) = delete;

    private:
        Interpreter& in_;
    };
    static constexpr int kMaxNesting = 2000;
    // Every recursive path of the parser passes through next(); it checks the stack depth
    // itself, so that no construct nested too deeply can overflow the stack (the parser runs
    // on a thread with a large stack, see Parser.cpp).
    void checkStack(const Token& at) {
        char here;
        if (stackBase_ && static_cast<std::size_t>(stackBase_ - &here) > stackBudget_)
            error(at, "constructs nested too deeply (parser stack exhausted)");
    }
    std::size_t stackBudget_ = std::size_t(6) << 20;
    char* stackBase_ = nullptr;

    const ParseOptions& options() const { return options_; }
    Interner& interner() { return interner_; }
    std::ostream& messages() { return *messages_; }
    double languageVersion() const { return languageVersion_; }
    double workingGamma() const { return scene_.settings.assumedGamma.value_or(1.0); }

private:
    friend class ExpressionParser;

    // A conditional or loop open in a frame.
    struct Block {
        enum Kind { If, While, For, Case } kind; // Case: a taken clause of a #switch
        Token where;
        std::size_t conditionPos = 0; // While: first token of "(cond)"; For: first body token
        std::size_t endPos = 0;       // position after the matching #end, once known (0: unknown)
        std::uint64_t iterations = 0;
        std::uint32_t forVar = 0;
        double forEnd = 0, forStep = 1;
    };
    // A stretch of tokens being read: a file, a macro body, a function body.
    struct Frame {
        enum Kind { File, Macro, FunctionBody } kind;
        std::uint32_t file;
        std::size_t pos, end;
        std::vector<Block> blocks;
        Token callSite;           // #include or macro call that opened it
        bool hasCallSite = false;
        std::uint32_t macroName = 0;
        std::size_t scopeDepth;   // symbol scopes to drop when the frame ends
        const Token* toks = nullptr; // the file's token vector (stable once loaded)
        // Array elements passed to a macro as bare arguments: copied back when the macro ends,
        // which is how POV-Ray's by-reference element parameters behave.
        struct WriteBack {
            std::shared_ptr<ArrayValue> array;
            std::size_t index;
            std::shared_ptr<Symbol> parameter;
        };
        std::vector<WriteBack> writeBacks = {};
    };
    void endMacroFrame(); // pops the current macro frame, writing element parameters back
    // Frames come and go with every macro call; their block stacks are recycled through
    // spareBlocks_ so that a macro with an #if in it does not allocate one per call.
    void pushFrame(const Frame& f) {
        frames_.push_back(f);
        Frame& top = frames_.back();
        top.toks = sources_.file(f.file).tokens.data();
        if (!spareBlocks_.empty()) {
            top.blocks = std::move(spareBlocks_.back());
            spareBlocks_.pop_back();
        }
    }
    void popFrame() {
        Frame& top = frames_.back();
        top.blocks.clear();
        if (top.blocks.capacity()) spareBlocks_.push_back(std::move(top.blocks));
        frames_.pop_back();
    }

    const Token& rawAt(std::size_t ahead = 0) const; // raw token in the current frame
    Token rawNext();
    bool frameEnded();   // at the end of the current frame: pop it if it is a file; true if popped
    void runDirective(const Token& hash);
    bool isSafeInLookahead(const Token& directive) const;
    void invokeMacro(const Token& name, const MacroDef& m);
    void includeFile(const Token& directive);
    void directiveDeclare(const Token& d, bool local);
    void directiveIf(const Token& d);
    void directiveIfdef(const Token& d, bool wantDefined);
    void directiveWhile(const Token& d);
    void directiveFor(const Token& d);
    void directiveSwitch(const Token& d);
    void directiveEnd(const Token& d);
    void directiveMacro(const Token& d);
    void directiveVersion(const Token& d);
    void directiveMessage(const Token& d);
    void directiveDefault(const Token& d);
    // file I/O (FileIO.cpp)
    void directiveFopen(const Token& d);
    void directiveFclose(const Token& d);
    void directiveRead(const Token& d);
    void directiveWrite(const Token& d);
    bool readDataValue(UserFile& f, Value& out, bool& atEnd);
    std::shared_ptr<UserFile> userFile(const Token& ident, const char* directive);
    void closeUserFile(const Token& ident);
    bool readPermitted(const std::string& path) const;
    // A file to read, found as POV-Ray's Locate_File finds it (the name, then with each of
    // `extensions`) and allowed by its file access policy; else a located error naming `what`.
    std::string findFileToRead(const Token& at, const std::string& given, const std::string& what,
                               const std::vector<std::string>& extensions);
    bool parseCondition(const Token& d); // "(expr)" -> truth
    // The condition of #if/#elseif/#while or the value of #switch/#case, under a HeaderGuard.
    Numeric directiveExpression();
    // Skips tokens of the current frame to the matching #else/#elseif/#end (stopAtElse) or #end.
    // Returns the directive it stopped at (already consumed).
    Token skipConditional(const Token& from, bool stopAtElse, bool stopAtCase);
    void enterElseBranches(const Token& from); // after a false #if: find the branch to take
    void checkIterations(Block& b);
    std::vector<int> parseArrayDims(const Token& at);
    void assignArrayElement(const Token& nameTok, const std::shared_ptr<Symbol>& sym, bool local);

    // scene statements
    void parseStatement(const Token& t);
    void addTopLevelObject(const std::shared_ptr<ObjectNode>& node, const Token& at);
    void parseGlobalSettings(const Token& kw);
    void parseBackground(const Token& kw);
    void parseFog(const Token& kw); // a fog { } of the scene (Settings::fogs)
    std::shared_ptr<const Object> freeze(const ObjectNode& node, const std::shared_ptr<const Texture>& inherited,
                                         const std::shared_ptr<const Interior>& inheritedInterior,
                                         const std::shared_ptr<const Texture>& inheritedInteriorTexture = nullptr);
    bool reportUnsupported(const UnsupportedList& list, const Token& usedAt);
    void collectUnsupported(const ObjectNode& node, UnsupportedList& out) const;
    void collectLights(const ObjectNode& node);

    ParseOptions options_;
    std::ostream* messages_;
    Interner interner_;
    SourceCache sources_;
    std::vector<Frame> frames_;
    std::vector<std::vector<Block>> spareBlocks_;
    std::vector<std::shared_ptr<Symbol>> argStack_; // macro arguments being parsed (nested calls stack up)
    std::vector<Token> pushback_;
    SymbolTable scopes_;
    std::set<std::string> warningsShown_;
    int macroDepth_ = 0;
    int nesting_ = 0;
    std::shared_ptr<ArrayValue> elementHolder_; // the array of the last element read (arrayElement)
    // Where a directive's own expression (the condition of #if, #elseif, #while, the value of
    // #switch or #case) is being parsed: the frame count and that frame's block count then.
    // A directive met by lookahead right after it, in that frame and block, belongs to the block
    // the directive is about to open (or to its skipped branch) and must not run yet.
    struct HeaderScope {
        std::size_t frames = 0, blocks = 0;
    } header_;
    struct HeaderGuard;
    bool debugLineOpen_ = false; // #debug text without a final newline: messages start a new line
    void endDebugLine() {
        if (debugLineOpen_) *messages_ << '\n';
        debugLineOpen_ = false;
    }
    std::size_t arrayElements_ = 0;
    std::uint64_t iterations_ = 0;
    std::size_t objectsFrozen_ = 0;
    int includeDepth_ = 0;
    double languageVersion_ = 3.7; // what `version` reads before any #version
    int stringEncoding_ = 0; // global_settings { charset }: 0 ascii (POV-Ray's default), 1 utf8, 2 sys
    bool versionSet_ = false;
    std::uint64_t fileBytes_ = 0; // read and written by user file I/O, all files together
    Token eofToken_;
    Token currentFunctionEnd_;

public:
    // State visible to item parsers.
    Scene scene_;
    std::shared_ptr<const TextureItem> defaultTexture_;
    // Function evaluation: parameter bindings of the innermost function call.
    std::vector<std::unordered_map<std::uint32_t, Numeric>> functionArgs_;
    Value evaluateFunction(const FunctionDef& f, const std::vector<Numeric>& args, const Token& at);
    std::vector<std::uint32_t> randomStreams_;
};

// Texture blocks in a row make a layered texture: `top`'s layers over `under`'s (POV-Ray's
// Link_Textures), with the unsupported features of both; `version` is the language version
// where the second block starts (`where`).
// `top` layered over `under`, which is consumed: where nothing else holds it its layers are
// moved, not copied, so that n texture blocks on one object cost O(n), not O(n^2).
std::shared_ptr<const TextureItem> layerTextures(const TextureItem& top, std::shared_ptr<const TextureItem> under,
                                                 double version, const SourceLocation& where);
// Moves the pattern of every layer by `t` (a transform of the texture or of its object).
void transformTexture(Texture& texture, const Transform& t);

} // namespace pencil::sdl
