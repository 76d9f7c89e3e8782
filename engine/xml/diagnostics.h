// Loading that goes on after an error (kestrel validate): a collector of located errors, and the rule
// that keeps one mistake from being reported again as the errors it causes further on.
//
// The rule (schemas/README.md, "Validating files"): an element whose reading fails is recorded and
// left out (what it declared before the error stays declared), and its content is not checked for
// unknown elements or attributes. It claims the names it would have declared: its `name` (its kind
// when unnamed), the `name` of every element inside it, and every attribute value in it that is a
// signal name (has a '/'). A later error that a name is unknown (a signal, a shaft, a component state)
// is withheld when a claimed name makes up whole '/'-separated parts of it, and counted as a skipped
// check; so is every element or check not made because what it depends on failed.
#pragma once

#include "xml/document.h"
#include "xml/error.h"

#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

// A name that is not declared: a LoadError like any other, which also says the name it looked for.
class UnknownNameError : public LoadError {
public:
    UnknownNameError(const XmlNode& where, std::string name, const std::string& message)
        : LoadError(where.file(), where.line(), where.path(), message), name_(std::move(name))
    {
    }
    const std::string& name() const { return name_; }

private:
    std::string name_;
};

// Fails at `where` with `message`, an error about the undeclared `name`.
[[noreturn]] inline void fail_unknown_name(const XmlNode& where, std::string name, const std::string& message)
{
    throw UnknownNameError(where, std::move(name), message);
}

class Diagnostics {
public:
    // Records `error`, or withholds it (a skipped check) when it is about a claimed name.
    void add(const LoadError& error);
    // `error` stopped the reading of `failed`, and of every child of `parent` called `name`: records it
    // as add() does, claims their names and exempts them from XmlDocument::check_all_used.
    void element_failed(const LoadError& error, const XmlNode& failed);
    void element_failed(const LoadError& error, const XmlNode& parent, const char* name);
    // `element` is not read because something it depends on failed: a skipped check.
    void skip(const XmlNode& element);
    void skip() { ++skipped_; }

    // The errors and claims of a file that this one names (a script's aircraft), placed in this file's
    // order at `line`, the element that names it.
    void merge(const Diagnostics& nested, int line);

    bool claimed(std::string_view name) const;
    // Every error, ordered by line (in this file; a nested file's at the line that names it), ties in
    // the order they were found.
    std::vector<LoadError> in_file_order() const;
    std::size_t error_count() const { return entries_.size(); }
    std::size_t skipped() const { return skipped_; }

private:
    struct Entry {
        LoadError error;
        int line; // where it sorts in this file
    };
    void claim_subtree(const XmlNode& failed);
    // Exempts `element` and all it holds from XmlDocument::check_all_used.
    static void excuse(const XmlNode& element);

    std::vector<Entry> entries_;
    std::set<std::string, std::less<>> claims_;
    std::size_t skipped_ = 0;
};

// Runs `read`; without a collector that is all, and an error propagates as it always did. With one,
// an error goes to `failed` and the result is false.
template <class Read, class Failed>
bool recover(Diagnostics* diagnostics, Read&& read, Failed&& failed)
{
    if (!diagnostics) {
        read();
        return true;
    }
    try {
        read();
        return true;
    } catch (const LoadError& e) {
        failed(e);
        return false;
    }
}

// Runs `read`, the reading of one element `unit`; a failure leaves `unit` out (the rule above).
template <class Read>
bool recover_element(Diagnostics* diagnostics, const XmlNode& unit, Read&& read)
{
    return recover(diagnostics, read, [&](const LoadError& e) { diagnostics->element_failed(e, unit); });
}

// The same for the children of `parent` called `name`, which `read` finds itself (so that a missing or
// repeated one is its error too).
template <class Read>
bool recover_child(Diagnostics* diagnostics, const XmlNode& parent, const char* name, Read&& read)
{
    return recover(diagnostics, read, [&](const LoadError& e) { diagnostics->element_failed(e, parent, name); });
}

} // namespace kestrel
