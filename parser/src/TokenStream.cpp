// The token stream: frames (files, macro bodies, function bodies), push-back, lookahead,
// and the dispatch of directives. Loops and macros jump within cached token vectors.
#include "ExpressionParser.h"

#include <cmath>

namespace pencil::sdl {

const Token& Interpreter::rawAt(std::size_t ahead) const {
    const Frame& f = frames_.back();
    const auto& toks = sources_.file(f.file).tokens;
    std::size_t p = f.pos + ahead;
    if (p >= f.end) {
        if (f.kind == Frame::FunctionBody) return currentFunctionEnd_;
        return toks[std::min(f.end, toks.size() - 1)];
    }
    return toks[p];
}

bool Interpreter::frameEnded() {
    Frame& f = frames_.back();
    if (f.pos < f.end) return false;
    if (f.kind != Frame::File || frames_.size() == 1) return false;
    if (!f.blocks.empty()) error(f.blocks.back().where, "missing #end for this directive before the end of the file");
    scopes_.popTo(f.scopeDepth);
    popFrame();
    --includeDepth_;
    return true;
}

Token Interpreter::rawNext() {
    for (;;) {
        Frame& f = frames_.back();
        if (f.pos < f.end) return f.toks[f.pos++];
        if (frameEnded()) continue;
        if (f.kind == Frame::File && !f.blocks.empty())
            error(f.blocks.back().where, "missing #end for this directive before the end of the file");
        if (f.kind == Frame::Macro)
            error(f.callSite, "the body of macro '" + interner_.name(f.macroName) + "' ended inside an open directive");
        return rawAt(0); // EndOfInput: main file or function body
    }
}

Token Interpreter::next() {
    if (stackBase_) {
        char here;
        if (static_cast<std::size_t>(stackBase_ - &here) > stackBudget_) checkStack(rawAt(0));
    }
    for (;;) {
        if (!pushback_.empty()) {
            Token t = pushback_.back();
            pushback_.pop_back();
            return t;
        }
        Frame& f = frames_.back();
        // The common case in place: a plain token of the current frame, not copied twice.
        if (f.pos < f.end && f.toks[f.pos].kind != TokenKind::Directive &&
            (f.toks[f.pos].kind != TokenKind::Identifier || !functionArgs_.empty()))
            return f.toks[f.pos++];
        Token t = rawNext();
        if (t.kind == TokenKind::Directive) {
            runDirective(t);
            continue;
        }
        if (t.kind == TokenKind::Identifier && functionArgs_.empty()) {
            if (Symbol* sym = findSymbol(t.symbol)) {
                if (auto* m = std::get_if<std::shared_ptr<const MacroDef>>(&sym->value)) {
                    auto keep = *m; // the call may redefine the macro
                    invokeMacro(t, *keep);
                    continue;
                }
            }
        }
        return t;
    }
}

void Interpreter::unget(const Token& t) { pushback_.push_back(t); }

// A directive may run during lookahead only if it cannot change a value that the expression
// being parsed is about to assign: branch skips and the end of a macro body are safe; the #end
// of a loop is not (it re-evaluates the loop condition before "#declare I = I + 1" finishes).
bool Interpreter::isSafeInLookahead(const Token& d) const {
    switch (d.keyword) {
    case kw_else:
    case kw_elseif:
    case kw_break: return !frames_.back().blocks.empty();
    case kw_case:
    case kw_range: {
        // Only the next clause of a matched #case (a fall-through): right after a #switch's
        // value, inside an enclosing #if or loop, the first #case is the switch's own.
        const Frame& f = frames_.back();
        return !f.blocks.empty() && f.blocks.back().kind == Block::Case;
    }
    case kw_end: {
        const Frame& f = frames_.back();
        if (f.blocks.empty()) return f.kind == Frame::Macro;
        auto k = f.blocks.back().kind;
        return k == Block::If || k == Block::Case;
    }
    default: return false;
    }
}

const Token& Interpreter::lookahead() {
    for (;;) {
        if (!pushback_.empty()) return pushback_.back();
        Frame& f = frames_.back();
        if (f.pos >= f.end) {
            if (f.kind == Frame::File && frames_.size() > 1 && f.blocks.empty()) {
                frameEnded();
                continue;
            }
            return rawAt(0);
        }
        const Token& t = f.toks[f.pos];
        if (t.kind == TokenKind::Directive &&
            !(header_.frames == frames_.size() && header_.blocks == f.blocks.size()) && isSafeInLookahead(t)) {
            Token d = t;
            ++f.pos;
            runDirective(d);
            continue;
        }
        return t;
    }
}

bool Interpreter::accept(Punct p) {
    if (lookahead().is(p)) {
        next();
        return true;
    }
    return false;
}

bool Interpreter::acceptKeyword(Keyword k) {
    if (lookahead().is(k)) {
        next();
        return true;
    }
    return false;
}

Token Interpreter::expect(Punct p, const char* context) {
    Token t = next();
    if (!t.is(p)) {
        std::string what = std::string("'") + punctSpelling(p) + "'";
        if (context && *context) what += std::string(" ") + context;
        unexpected(t, what.c_str());
    }
    return t;
}

Token Interpreter::expect(Punct p, const char* phrase, const Token& subject) {
    Token t = next();
    if (!t.is(p)) {
        std::string context = std::string(phrase) + " '" + spelling(subject) + "'";
        std::string what = std::string("'") + punctSpelling(p) + "' " + context;
        unexpected(t, what.c_str());
    }
    return t;
}

void Interpreter::runDirective(const Token& d) {
    switch (d.keyword) {
    case kw_declare: directiveDeclare(d, false); return;
    case kw_local: directiveDeclare(d, true); return;
    case kw_undef: {
        Token name = rawNext();
        if (name.kind != TokenKind::Identifier) unexpected(name, "an identifier after #undef");
        if (scopes_.unbindInnermost(name.symbol)) return;
        warning(name, "#undef of '" + spelling(name) + "', which is not declared");
        return;
    }
    case kw_if: directiveIf(d); return;
    case kw_ifdef: directiveIfdef(d, true); return;
    case kw_ifndef: directiveIfdef(d, false); return;
    case kw_else:
    case kw_elseif: {
        Frame& f = frames_.back();
        if (d.keyword == kw_else && !f.blocks.empty() && f.blocks.back().kind == Block::Case)
            return; // a taken #case falls through into the #else body, as in POV-Ray
        if (f.blocks.empty() || (f.blocks.back().kind != Block::If && f.blocks.back().kind != Block::Case))
            error(d, "#" + spelling(d) + " without a matching #if");
        // We were in a branch that was taken: everything up to the #end is skipped.
        Token openedBy = f.blocks.back().where;
        skipConditional(openedBy, false, false);
        frames_.back().blocks.pop_back();
        return;
    }
    case kw_end: directiveEnd(d); return;
    case kw_while: directiveWhile(d); return;
    case kw_for: directiveFor(d); return;
    case kw_switch: directiveSwitch(d); return;
    case kw_case:
    case kw_range: {
        Frame& f = frames_.back();
        if (f.blocks.empty() || f.blocks.back().kind != Block::Case)
            error(d, "#" + spelling(d) + " outside of a #switch");
        // Reached the next clause while executing a matched one: like C, fall through. The
        // clause's own value is not evaluated.
        Token lp = rawNext();
        if (!lp.is(Punct::LParen)) unexpected(lp, "'(' after #case");
        int depth = 1;
        while (depth > 0) {
            Token t = rawNext();
            if (t.kind == TokenKind::EndOfInput) error(lp, "unclosed '(' in #case");
            if (t.is(Punct::LParen)) ++depth;
            if (t.is(Punct::RParen)) --depth;
        }
        return;
    }
    case kw_break: {
        // Leave the innermost #switch clause or loop, closing the #if blocks on the way.
        for (;;) {
            Frame& f = frames_.back();
            if (f.blocks.empty() && f.kind == Frame::Macro) { // #break returns from a macro
                endMacroFrame();
                return;
            }
            if (f.blocks.empty()) error(d, "#break outside of a #switch, #while, #for or macro");
            Block b = f.blocks.back();
            if (b.kind == Block::While || b.kind == Block::For) {
                if (b.endPos) frames_.back().pos = b.endPos;
                else skipConditional(b.where, false, false);
                frames_.back().blocks.pop_back();
                return;
            }
            skipConditional(b.where, false, false);
            frames_.back().blocks.pop_back();
            if (b.kind == Block::Case) return;
        }
    }
    case kw_macro: directiveMacro(d); return;
    case kw_include: includeFile(d); return;
    case kw_version: directiveVersion(d); return;
    case kw_debug:
    case kw_warning:
    case kw_error: directiveMessage(d); return;
    case kw_default: directiveDefault(d); return;
    case kw_fopen: directiveFopen(d); return;
    case kw_fclose: directiveFclose(d); return;
    case kw_read: directiveRead(d); return;
    case kw_write: directiveWrite(d); return;
    default: break;
    }
    if (d.keyword == kw_unsupported || d.keyword < kw_count)
        error(d, "the directive '#" + spelling(d) + "' is not supported");
}

// Marks the parse of a directive's own expression for the span of a scope (HeaderScope).
struct Interpreter::HeaderGuard {
    Interpreter& in;
    HeaderScope saved;
    explicit HeaderGuard(Interpreter& i) : in(i), saved(i.header_) {
        in.header_ = HeaderScope{in.frames_.size(), in.frames_.back().blocks.size()};
    }
    ~HeaderGuard() { in.header_ = saved; }
    HeaderGuard(const HeaderGuard&) = delete;
    HeaderGuard& operator=(const HeaderGuard&) = delete;
};

Numeric Interpreter::directiveExpression() {
    HeaderGuard header(*this);
    return parseExpression(); // parenthesised: the full grammar applies
}

bool Interpreter::parseCondition(const Token& d) {
    Token at = lookahead();
    Numeric n = directiveExpression();
    if (!n.isFloat()) error(at, "the condition of #" + spelling(d) + " must be a float");
    double v = n.v[0];
    return std::abs(v) > 1e-10;
}

Token Interpreter::skipConditional(const Token& from, bool stopAtElse, bool stopAtCase) {
    Frame& f = frames_.back();
    const auto& toks = sources_.file(f.file).tokens;
    int depth = 0;
    for (;;) {
        if (f.pos >= f.end)
            error(from, "missing #end for this #" + spelling(from) +
                            (f.kind == Frame::Macro ? " inside the macro body" : " before the end of the file"));
        const Token& t = toks[f.pos++];
        if (t.kind != TokenKind::Directive) continue;
        switch (t.keyword) {
        case kw_if:
        case kw_ifdef:
        case kw_ifndef:
        case kw_while:
        case kw_for:
        case kw_switch:
        case kw_macro: ++depth; break;
        case kw_end:
            if (depth == 0) return t;
            --depth;
            break;
        case kw_else:
        case kw_elseif:
            if (depth == 0 && stopAtElse) return t;
            break;
        case kw_case:
        case kw_range:
            if (depth == 0 && stopAtCase) return t;
            break;
        default: break;
        }
    }
}

void Interpreter::enterElseBranches(const Token& from) {
    for (;;) {
        Token stop = skipConditional(from, true, false);
        if (stop.keyword == kw_end) return;
        if (stop.keyword == kw_else) {
            frames_.back().blocks.push_back(Block{Block::If, from});
            return;
        }
        // #elseif (cond)
        if (parseCondition(stop)) {
            frames_.back().blocks.push_back(Block{Block::If, from});
            return;
        }
    }
}

void Interpreter::directiveIf(const Token& d) {
    if (parseCondition(d)) frames_.back().blocks.push_back(Block{Block::If, d});
    else enterElseBranches(d);
}

// Whether the identifier `name` (read raw: a macro's name is not called) is declared, or with
// indices A[i]... whether that element is initialised (an index out of range: not defined).
bool Interpreter::nameDefined(const Token& name) {
    if (name.kind == TokenKind::Keyword) return false; // reserved words are never "declared"
    if (name.kind != TokenKind::Identifier) unexpected(name, "an identifier");
    auto sym = lookup(name.symbol);
    if (!sym) return false;
    if (!rawAt(0).is(Punct::LBracket)) return true;
    auto* arrp = std::get_if<std::shared_ptr<ArrayValue>>(&sym->value);
    if (!arrp) error(rawAt(0), "'" + spelling(name) + "' is not an array");
    auto keep = *arrp; // the index expression may redeclare the array
    auto* arr = &keep;
    bool defined = true;
    std::size_t index = 0;
    for (std::size_t dim = 0; rawAt(0).is(Punct::LBracket); ++dim) {
        rawNext();
        double i = parseFloat();
        Token rb = expect(Punct::RBracket, "after the array index");
        if (dim >= (*arr)->dims.size()) error(rb, "too many indices for '" + spelling(name) + "'");
        long k = static_cast<long>(std::clamp(checkedInteger(i, rb), -1LL, 1LL << 40));
        if (k < 0 || k >= (*arr)->dims[dim]) {
            defined = false;
            index = ~std::size_t(0);
        } else if (index != ~std::size_t(0)) {
            index = index * (*arr)->dims[dim] + k;
        }
    }
    if (index != ~std::size_t(0)) defined = !std::holds_alternative<std::monostate>((*arr)->elements[index]);
    return defined;
}

void Interpreter::directiveIfdef(const Token& d, bool wantDefined) {
    Token lp = rawNext();
    bool paren = lp.is(Punct::LParen);
    Token name = paren ? rawNext() : lp;
    const bool defined = nameDefined(name);
    if (paren) expect(Punct::RParen, "after the identifier");
    if (defined == wantDefined) frames_.back().blocks.push_back(Block{Block::If, d});
    else enterElseBranches(d);
}

void Interpreter::checkIterations(Block& b) {
    ++b.iterations;
    // Counted over all loops: nested loops must not multiply the limit.
    if (++iterations_ > options_.maxIterations)
        error(b.where, "loop exceeded " + std::to_string(options_.maxIterations) +
                           " iterations (raise the limit with --max-iterations)");
}

void Interpreter::directiveWhile(const Token& d) {
    std::size_t condPos = frames_.back().pos;
    if (!pushback_.empty()) error(d, "internal: #while with pending tokens");
    if (parseCondition(d)) {
        Block b{Block::While, d};
        b.conditionPos = condPos;
        frames_.back().blocks.push_back(b);
    } else {
        skipConditional(d, false, false);
    }
}

void Interpreter::directiveFor(const Token& d) {
    expect(Punct::LParen, "after #for");
    Token name = rawNext();
    if (name.kind != TokenKind::Identifier) unexpected(name, "the loop variable of #for");
    expect(Punct::Comma, "after the loop variable");
    double start = parseFloat();
    expect(Punct::Comma, "after the start value");
    double end = parseFloat();
    double step = 1.0;
    if (accept(Punct::Comma)) step = parseFloat();
    Token rp = expect(Punct::RParen, "to close #for");
    if (std::abs(step) < 1e-10) error(rp, "#for step must not be zero");
    declare(name.symbol, Numeric::scalar(start), true, name); // like #local, as POV-Ray
    bool run = step > 0 ? start <= end + 1e-10 : start >= end - 1e-10;
    if (run) {
        Block b{Block::For, d};
        b.conditionPos = frames_.back().pos;
        b.forVar = name.symbol;
        b.forEnd = end;
        b.forStep = step;
        frames_.back().blocks.push_back(b);
    } else {
        skipConditional(d, false, false);
    }
}

void Interpreter::directiveSwitch(const Token& d) {
    Token at = lookahead();
    Numeric sv = directiveExpression();
    if (!sv.isFloat()) error(at, "the value of #switch must be a float");
    double value = sv.v[0];
    for (;;) {
        Token stop = skipConditional(d, true, true);
        if (stop.keyword == kw_end) return;
        bool match = false;
        if (stop.keyword == kw_else) {
            match = true;
        } else if (stop.keyword == kw_case) {
            Token cat = lookahead();
            Numeric cv = directiveExpression();
            if (!cv.isFloat()) error(cat, "the value of #case must be a float");
            double c = cv.v[0];
            match = std::abs(c - value) < 1e-10;
        } else if (stop.keyword == kw_range) {
            expect(Punct::LParen, "after #range");
            double lo = parseFloat();
            expect(Punct::Comma, "between the bounds of #range");
            double hi = parseFloat();
            expect(Punct::RParen, "to close #range");
            match = lo <= value && value <= hi;
        } else if (stop.keyword == kw_elseif) {
            error(stop, "#elseif inside #switch");
        }
        if (match) {
            frames_.back().blocks.push_back(Block{Block::Case, d});
            return;
        }
    }
}

void Interpreter::directiveEnd(const Token& d) {
    Frame& f = frames_.back();
    if (f.blocks.empty()) {
        if (f.kind == Frame::Macro) {
            endMacroFrame();
            return;
        }
        error(d, "#end without a matching #if, #while, #for, #switch or #macro");
    }
    Block& b = f.blocks.back();
    switch (b.kind) {
    case Block::If:
    case Block::Case: f.blocks.pop_back(); return;
    case Block::While: {
        b.endPos = f.pos;
        checkIterations(b);
        f.pos = b.conditionPos;
        Token where = b.where;
        std::size_t endPos = b.endPos;
        if (!parseCondition(where)) {
            Frame& g = frames_.back();
            g.pos = endPos;
            g.blocks.pop_back();
        }
        return;
    }
    case Block::For: {
        b.endPos = f.pos;
        checkIterations(b);
        Symbol* sym = findSymbol(b.forVar);
        auto* n = sym ? std::get_if<Numeric>(&sym->value) : nullptr;
        if (!n || !n->isFloat()) error(b.where, "the #for loop variable is no longer a float");
        double v = n->v[0] + b.forStep;
        n->v[0] = v;
        if (b.forStep > 0 ? v <= b.forEnd + 1e-10 : v >= b.forEnd - 1e-10) {
            f.pos = b.conditionPos;
        } else {
            f.blocks.pop_back();
        }
        return;
    }
    }
}

void Interpreter::directiveMacro(const Token& d) {
    Token name = rawNext();
    if (name.kind == TokenKind::Keyword)
        error(name, "cannot use the reserved word '" + spelling(name) + "' as a macro name");
    if (name.kind != TokenKind::Identifier) unexpected(name, "a macro name after #macro");
    auto m = std::make_shared<MacroDef>();
    m->name = name.symbol;
    m->where = locationOf(name);
    Token lp = rawNext();
    if (!lp.is(Punct::LParen)) unexpected(lp, "'(' after the macro name");
    if (!rawAt(0).is(Punct::RParen)) {
        for (;;) {
            Token p = rawNext();
            if (p.kind != TokenKind::Identifier) unexpected(p, "a parameter name");
            m->params.push_back(p.symbol);
            if (rawAt(0).is(Punct::Comma)) rawNext(); // commas between parameters are optional
            if (rawAt(0).is(Punct::RParen)) {
                rawNext();
                break;
            }
        }
    } else {
        rawNext();
    }
    Frame& f = frames_.back();
    m->file = f.file;
    m->bodyBegin = f.pos;
    skipConditional(d, false, false);
    m->bodyEnd = frames_.back().pos - 1; // index of the closing #end
    declare(name.symbol, std::shared_ptr<const MacroDef>(m), false, name);
}

void Interpreter::endMacroFrame() {
    Frame& f = frames_.back();
    for (auto& wb : f.writeBacks)
        if (wb.index < wb.array->elements.size()) wb.array->elements[wb.index] = wb.parameter->value;
    scopes_.popTo(f.scopeDepth);
    popFrame();
    --macroDepth_;
}

void Interpreter::invokeMacro(const Token& name, const MacroDef& m) {
    Token lp = next();
    if (!lp.is(Punct::LParen)) unexpected(lp, ("'(' to call the macro '" + spelling(name) + "'").c_str());
    // The arguments stack up on argStack_ (an argument may call a macro itself) and are
    // bound once all are read.
    const std::size_t base = argStack_.size();
    struct Unstack { // on every way out, errors included
        std::vector<std::shared_ptr<Symbol>>& stack;
        std::size_t base;
        ~Unstack() { stack.resize(base); }
    } unstack{argStack_, base};
    std::vector<Frame::WriteBack> pendingWriteBacks;
    if (!accept(Punct::RParen)) {
        for (;;) {
            // A bare identifier is passed by reference: the macro may #declare into it.
            if (pushback_.empty() && rawAt(0).kind == TokenKind::Identifier &&
                (rawAt(1).is(Punct::Comma) || rawAt(1).is(Punct::RParen))) {
                if (auto sym = lookup(rawAt(0).symbol);
                    sym && !std::holds_alternative<std::shared_ptr<const MacroDef>>(sym->value) &&
                    !std::holds_alternative<std::shared_ptr<const FunctionDef>>(sym->value)) {
                    rawNext();
                    argStack_.push_back(std::move(sym));
                    goto separator;
                }
            }
            // An array element alone, A[i], is passed by reference too (written back at the end).
            if (pushback_.empty() && rawAt(0).kind == TokenKind::Identifier && rawAt(1).is(Punct::LBracket)) {
                auto sym = lookup(rawAt(0).symbol);
                auto* arr = sym ? std::get_if<std::shared_ptr<ArrayValue>>(&sym->value) : nullptr;
                if (arr) {
                    Token arrayName = rawNext();
                    // A[i][j] with A[i] an array: the element of the inner array is the one passed.
                    auto [keep, index] = elementAt(arrayName, *arr);
                    Value element = keep->elements[index];
                    if (std::holds_alternative<std::monostate>(element))
                        error(arrayName, "array element of '" + spelling(arrayName) + "' used before it was initialised");
                    auto s = newSymbol();
                    s->declaredAt = locationOf(name);
                    if (lookahead().is(Punct::Comma) || lookahead().is(Punct::RParen)) {
                        s->value = element;
                        pendingWriteBacks.push_back(Frame::WriteBack{keep, index, s});
                    } else if (auto* n = std::get_if<Numeric>(&element)) {
                        ExpressionParser p(*this); // the element begins a longer expression
                        p.pendingPrimary = *n;
                        s->value = p.additive();
                    } else {
                        s->value = element;
                    }
                    argStack_.push_back(std::move(s));
                    goto separator;
                }
            }
            {
                auto s = newSymbol();
                s->value = parseRValue();
                s->declaredAt = locationOf(name);
                argStack_.push_back(std::move(s));
            }
        separator:
            if (accept(Punct::RParen)) break;
            accept(Punct::Comma); // commas between arguments are optional
            if (lookahead().kind == TokenKind::EndOfInput) unexpected(lookahead(), "')' to end the macro arguments");
        }
    }
    const std::size_t given = argStack_.size() - base;
    if (given != m.params.size())
        error(name, "macro '" + spelling(name) + "' takes " + std::to_string(m.params.size()) + " parameter" +
                        (m.params.size() == 1 ? "" : "s") + " but " + std::to_string(given) +
                        (given == 1 ? " was" : " were") + " given (declared at " + m.where.str() + ")");
    if (macroDepth_ + 1 > options_.maxMacroDepth)
        error(name, "macro calls nested deeper than " + std::to_string(options_.maxMacroDepth) +
                        " (runaway recursion?)");
    Frame fr{Frame::Macro, m.file, m.bodyBegin, m.bodyEnd + 1, {}, name, true, name.symbol, scopes_.depth()};
    scopes_.push();
    for (std::size_t i = 0; i < m.params.size(); ++i)
        if (argStack_[base + i]) scopes_.bindCurrent(m.params[i], std::move(argStack_[base + i]));
    pushFrame(fr);
    frames_.back().writeBacks = std::move(pendingWriteBacks);
    ++macroDepth_;
}

} // namespace pencil::sdl
