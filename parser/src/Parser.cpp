// parseScene(): sets up the interpreter, runs the main file, returns the immutable Scene.
#include "ExpressionParser.h"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <cctype>

#include <pthread.h>

// AddressSanitizer builds: GCC says so with __SANITIZE_ADDRESS__, clang with __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define PENCIL_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PENCIL_ADDRESS_SANITIZER 1
#endif
#endif

namespace pencil {
namespace sdl {

Interpreter::Interpreter(const ParseOptions& options)
    : options_(options), messages_(options.messages ? options.messages : &std::cerr), sources_(interner_) {
    auto tex = std::make_shared<TextureItem>();
    tex->value.pigment.colour = Colour{}; // POV-Ray's default pigment is black
    defaultTexture_ = tex;
}

// "// -w320 -h240" in the first lines: the intended image size (POV-Ray distribution convention).
void readHeaderSize(const std::string& text, Scene& scene) {
    // "-w320" / "+W320": a sign, the letter, digits. Written by hand: std::regex recurses per
    // character and overflows the stack on very long comment lines.
    auto find = [](const std::string& s, char letter) -> std::optional<int> {
        for (std::size_t i = 0; i + 2 < s.size(); ++i) {
            if ((s[i] != '-' && s[i] != '+') || std::tolower(static_cast<unsigned char>(s[i + 1])) != letter) continue;
            std::size_t j = i + 2;
            long long v = 0;
            while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j])) && v < 1000000) v = v * 10 + (s[j++] - '0');
            if (j > i + 2 && v > 0 && v <= 100000) return static_cast<int>(v);
        }
        return std::nullopt;
    };
    std::size_t pos = 0;
    for (int line = 0; line < 40 && pos < text.size(); ++line) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string l = text.substr(pos, end - pos);
        pos = end + 1;
        auto c = l.find("//");
        if (c == std::string::npos) continue;
        std::string comment = l.substr(c + 2);
        if (!scene.headerWidth) scene.headerWidth = find(comment, 'w');
        if (!scene.headerHeight) scene.headerHeight = find(comment, 'h');
        if (scene.headerWidth && scene.headerHeight) return;
    }
}

Scene Interpreter::run(std::uint32_t mainFile) {
    auto start = std::chrono::steady_clock::now();
    scopes_.push(); // the global table; the main file writes #local here too
    Token at;
    at.file = mainFile;
    at.line = 1;
    at.column = 1;
    // Identifiers POV-Ray's front end declares before parsing (a still render: no animation).
    const std::pair<const char*, double> frontEnd[] = {
        {"clock_delta", options_.clockDelta},   {"initial_clock", options_.initialClock},
        {"final_clock", options_.finalClock},   {"initial_frame", options_.initialFrame},
        {"final_frame", options_.finalFrame},   {"frame_number", options_.frameNumber}};
    for (const auto& [name, value] : frontEnd) declare(interner_.intern(name), Numeric::scalar(value), false, at);
    declare(interner_.intern("image_width"), Numeric::scalar(options_.imageWidth), false, at);
    declare(interner_.intern("image_height"), Numeric::scalar(options_.imageHeight), false, at);
    declare(interner_.intern("input_file_name"), sources_.file(mainFile).displayName, false, at);
    for (const auto& [name, value] : options_.declares) {
        Value v;
        char* end = nullptr;
        double d = std::strtod(value.c_str(), &end);
        if (!value.empty() && end && *end == '\0') v = Numeric::scalar(d);
        else if (value.size() >= 2 && value.front() == '"' && value.back() == '"') v = value.substr(1, value.size() - 2);
        else v = value;
        declare(interner_.intern(name), std::move(v), false, at);
    }
    const SourceFile& f = sources_.file(mainFile);
    pushFrame(Frame{Frame::File, mainFile, 0, f.tokens.size() - 1, {}, Token{}, false, 0, 1});
    scene_.sourceFile = f.displayName;
    readHeaderSize(f.text, scene_);
    for (;;) {
        Token t = next();
        if (t.kind == TokenKind::EndOfInput) {
            if (frames_.size() == 1) break;
            error(t, "unexpected end of a function body");
        }
        parseStatement(t);
    }
    for (std::size_t i = 0; i < sources_.size(); ++i) scene_.filesRead.push_back(sources_.file(static_cast<std::uint32_t>(i)).path);
    scene_.settings.languageVersion = languageVersion_;
    scene_.settings.versionSet = versionSet_;
    if (!versionSet_)
        warning(SourceLocation{f.internedName, 1, 1},
                "no #version directive: POV-Ray 3.7 treats the scene as version 3.62 (legacy lighting)");
    scene_.parseSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(scene_);
}

} // namespace sdl

namespace {
Scene runParserHere(const ParseOptions& options, const std::function<std::uint32_t(sdl::Interpreter&)>& load,
                    std::size_t stackBudget) {
    sdl::Interpreter interp(options);
    char base;
    interp.stackBase_ = &base;
    interp.stackBudget_ = stackBudget;
    std::uint32_t index;
    try {
        index = load(interp);
    } catch (const sdl::LexError& e) {
        interp.lexFailure(e);
    }
    try {
        return interp.run(index);
    } catch (const sdl::LexError& e) {
        interp.lexFailure(e);
    }
}

// Scene files may nest macros, includes and expressions deeply; the parser is recursive, so it
// runs on a thread with a 512 MiB stack (reserved, touched only as used) and checks its depth.
Scene runParser(const ParseOptions& options, const std::function<std::uint32_t(sdl::Interpreter&)>& load) {
    struct Job {
        const ParseOptions* options;
        const std::function<std::uint32_t(sdl::Interpreter&)>* load;
        std::optional<Scene> scene;
        std::exception_ptr error;
    } job{&options, &load, std::nullopt, nullptr};
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, std::size_t(512) << 20);
    pthread_t thread;
    auto body = [](void* p) -> void* {
        auto* j = static_cast<Job*>(p);
        try {
#if defined(PENCIL_ADDRESS_SANITIZER)
            // AddressSanitizer mishandles exceptions thrown far down a very deep stack.
            const std::size_t budget = std::size_t(48) << 20;
#else
            const std::size_t budget = std::size_t(400) << 20;
#endif
            j->scene = runParserHere(*j->options, *j->load, budget);
        } catch (...) {
            j->error = std::current_exception();
        }
        return nullptr;
    };
    if (pthread_create(&thread, &attr, body, &job) != 0) {
        pthread_attr_destroy(&attr);
        return runParserHere(options, load, std::size_t(6) << 20); // no thread to be had: parse here, with the default stack
    }
    pthread_attr_destroy(&attr);
    pthread_join(thread, nullptr);
    if (job.error) std::rethrow_exception(job.error);
    return std::move(*job.scene);
}
} // namespace

std::pair<std::optional<int>, std::optional<int>> headerImageSize(const std::string& text) {
    Scene s;
    sdl::readHeaderSize(text, s);
    return {s.headerWidth, s.headerHeight};
}

Scene parseScene(const std::string& path, const ParseOptions& options) {
    return runParser(options, [&](sdl::Interpreter& in) { return in.sources().load(path, path); });
}

Scene parseSceneText(const std::string& text, const std::string& name, const ParseOptions& options) {
    return runParser(options, [&](sdl::Interpreter& in) { return in.sources().loadText(text, name, name); });
}

} // namespace pencil
