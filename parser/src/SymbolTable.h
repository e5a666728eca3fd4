#pragma once
// The stack of symbol tables (global, one per include file, one per macro call) with shallow
// binding: each identifier keeps its own stack of bindings, innermost last, so a lookup is one
// index instead of a hash probe per open table (macro-heavy scenes look names up constantly).
#include "Value.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace pencil::sdl {

class SymbolTable {
public:
    std::size_t depth() const { return depth_; }
    // A table's name list is kept when the table closes (cleared, not freed): a macro call
    // opens and closes one, and would otherwise allocate it anew each time.
    void push() {
        if (depth_ == scopes_.size()) scopes_.emplace_back();
        ++depth_;
    }
    void popTo(std::size_t depth) {
        while (depth_ > depth) {
            std::vector<std::uint32_t>& names = scopes_[--depth_];
            for (std::uint32_t id : names) bindings_[id].pop_back();
            names.clear();
        }
    }

    const std::shared_ptr<Symbol>* find(std::uint32_t id) const {
        if (id >= bindings_.size() || bindings_[id].empty()) return nullptr;
        return &bindings_[id].back().symbol;
    }
    // The binding in the innermost table, if the identifier has one there.
    const std::shared_ptr<Symbol>* findInCurrent(std::uint32_t id) const {
        const std::shared_ptr<Symbol>* s = find(id);
        return s && bindings_[id].back().scope + 1 == depth_ ? s : nullptr;
    }
    // Binds (or rebinds) id in table `scope` (0 = global, depth()-1 = innermost).
    void bind(std::size_t scope, std::uint32_t id, std::shared_ptr<Symbol> symbol) {
        if (id >= bindings_.size()) bindings_.resize(id + 1);
        auto& stack = bindings_[id];
        // Keep each identifier's stack ordered by table.
        auto it = stack.end();
        while (it != stack.begin() && (it - 1)->scope >= scope) {
            if ((it - 1)->scope == scope) {
                (it - 1)->symbol = std::move(symbol);
                return;
            }
            --it;
        }
        stack.insert(it, Binding{static_cast<std::uint32_t>(scope), std::move(symbol)});
        scopes_[scope].push_back(id);
    }
    void bindCurrent(std::uint32_t id, std::shared_ptr<Symbol> symbol) { bind(depth_ - 1, id, std::move(symbol)); }
    // #undef: drops the innermost binding.
    bool unbindInnermost(std::uint32_t id) {
        if (id >= bindings_.size() || bindings_[id].empty()) return false;
        std::uint32_t scope = bindings_[id].back().scope;
        bindings_[id].pop_back();
        auto& names = scopes_[scope];
        for (auto it = names.begin(); it != names.end(); ++it)
            if (*it == id) {
                names.erase(it);
                break;
            }
        return true;
    }
    template <class F> void forEachName(F&& f) const {
        for (std::size_t id = 0; id < bindings_.size(); ++id)
            if (!bindings_[id].empty()) f(static_cast<std::uint32_t>(id));
    }

private:
    struct Binding {
        std::uint32_t scope;
        std::shared_ptr<Symbol> symbol;
    };
    std::vector<std::vector<Binding>> bindings_;    // by identifier
    std::vector<std::vector<std::uint32_t>> scopes_; // identifiers bound in each table (the first depth_ open)
    std::size_t depth_ = 0;
};

} // namespace pencil::sdl
