#include "script/condition.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace kestrel {

// Recursive descent over:  or := and ('or' and)* ; and := unary ('and' unary)* ;
// unary := 'not' unary | '(' or ')' | operand cmp operand ; operand := name | number [unit].
// It recurses only into '(' and `not`, at most max_condition_depth levels.
class ConditionParser {
public:
    ConditionParser(std::string_view text, const NameResolver& resolve) : text_(text), resolve_(resolve) {}

    Condition run()
    {
        Condition c;
        c.text_ = std::string(text_);
        c_ = &c;
        c.root_ = parse_or();
        skip_space();
        if (pos_ != text_.size())
            fail("unexpected '" + excerpt(text_.substr(pos_)) + "'");
        return c;
    }

private:
    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::invalid_argument("in condition '" + excerpt(text_) + "': " + what);
    }

    // A long condition is quoted by its start, so that an error stays one readable line.
    static std::string excerpt(std::string_view s)
    {
        std::size_t shown = 60;
        if (s.size() <= shown)
            return std::string(s);
        while (shown > 0 && (static_cast<unsigned char>(s[shown]) & 0xC0) == 0x80)
            --shown; // not inside a UTF-8 character
        return std::string(s.substr(0, shown)) + "…";
    }

    void skip_space()
    {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])))
            ++pos_;
    }

    static bool word_char(char ch)
    {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '/' || ch == '-' || ch == '.' ||
               ch == '*' || ch == '^' || ch == '%';
    }

    std::string_view peek_word()
    {
        skip_space();
        std::size_t end = pos_;
        while (end < text_.size() && word_char(text_[end]))
            ++end;
        return text_.substr(pos_, end - pos_);
    }

    bool take_keyword(std::string_view kw)
    {
        if (peek_word() == kw) {
            pos_ += kw.size();
            return true;
        }
        return false;
    }

    std::uint32_t add(Condition::Node n)
    {
        c_->nodes_.push_back(n);
        return static_cast<std::uint32_t>(c_->nodes_.size() - 1);
    }

    std::uint32_t parse_or() { return parse_chain(Condition::Node::Op::any); }

    // One `or` chain of `and` chains, or one `and` chain of unaries: a single node for the whole chain.
    std::uint32_t parse_chain(Condition::Node::Op op)
    {
        const bool any = op == Condition::Node::Op::any;
        const auto term = [&] { return any ? parse_chain(Condition::Node::Op::all) : parse_unary(); };
        std::vector<std::uint32_t> terms{term()};
        while (take_keyword(any ? "or" : "and"))
            terms.push_back(term());
        if (terms.size() == 1)
            return terms.front();
        Condition::Node n;
        n.op = op;
        n.first = static_cast<std::uint32_t>(c_->operands_.size());
        n.count = static_cast<std::uint32_t>(terms.size());
        c_->operands_.insert(c_->operands_.end(), terms.begin(), terms.end());
        return add(n);
    }

    // Each '(' and `not` is one level deeper, both here and in Condition::eval.
    void descend()
    {
        if (++depth_ > max_condition_depth)
            fail("parentheses and 'not' nested more than " + std::to_string(max_condition_depth) +
                 " levels deep (the limit), at character " + std::to_string(pos_ + 1));
    }

    std::uint32_t parse_unary()
    {
        if (take_keyword("not")) {
            descend();
            Condition::Node n;
            n.op = Condition::Node::Op::negate;
            n.first = parse_unary();
            --depth_;
            return add(n);
        }
        skip_space();
        if (pos_ < text_.size() && text_[pos_] == '(') {
            descend();
            ++pos_;
            const std::uint32_t inner = parse_or();
            skip_space();
            if (pos_ >= text_.size() || text_[pos_] != ')')
                fail("missing ')'");
            ++pos_;
            --depth_;
            return inner;
        }
        return parse_comparison();
    }

    std::uint32_t parse_comparison()
    {
        Condition::Node n;
        n.a = parse_operand();
        skip_space();
        const std::string_view rest = text_.substr(pos_);
        struct Op {
            const char* text;
            Condition::Compare cmp;
        };
        static const Op ops[] = {{"<=", Condition::Compare::le}, {">=", Condition::Compare::ge},
                                 {"==", Condition::Compare::eq}, {"!=", Condition::Compare::ne},
                                 {"<", Condition::Compare::lt},  {">", Condition::Compare::gt}};
        bool found = false;
        for (const auto& op : ops)
            if (rest.substr(0, std::string_view(op.text).size()) == op.text) {
                n.cmp = op.cmp;
                pos_ += std::string_view(op.text).size();
                found = true;
                break;
            }
        if (!found)
            fail("expected a comparison (< <= > >= == !=) after '" + describe_operand(n.a) + "'");
        n.b = parse_operand();
        if (n.a.kind == ValueRef::Kind::constant && n.b.kind == ValueRef::Kind::constant)
            fail("a comparison needs at least one signal or variable");
        if (!(n.a.dim == n.b.dim))
            fail("cannot compare " + describe(n.a.dim) + " with " + describe(n.b.dim) +
                 (n.a.kind == ValueRef::Kind::constant || n.b.kind == ValueRef::Kind::constant
                      ? " (write the constant with a unit, e.g. '55 kt')"
                      : ""));
        return add(n);
    }

    std::string describe_operand(const ValueRef& r) const
    {
        return r.kind == ValueRef::Kind::constant ? std::to_string(r.value) : last_name_;
    }

    ValueRef parse_operand()
    {
        skip_space();
        if (pos_ >= text_.size())
            fail("expected a signal, a variable or a number at the end");
        const char ch = text_[pos_];
        const bool number = std::isdigit(static_cast<unsigned char>(ch)) || ch == '.' ||
                            ((ch == '-' || ch == '+') && pos_ + 1 < text_.size() &&
                             (std::isdigit(static_cast<unsigned char>(text_[pos_ + 1])) || text_[pos_ + 1] == '.'));
        if (number) {
            double v = 0.0;
            const char* first = text_.data() + pos_ + (ch == '+' ? 1 : 0);
            const auto [end, ec] = std::from_chars(first, text_.data() + text_.size(), v);
            if (ec != std::errc() || !std::isfinite(v))
                fail("malformed number at '" + excerpt(text_.substr(pos_)) + "'");
            pos_ = static_cast<std::size_t>(end - text_.data());
            ValueRef r;
            r.kind = ValueRef::Kind::constant;
            // A unit may follow: anything up to a space, a parenthesis or a comparison.
            skip_space();
            std::size_t stop = pos_;
            while (stop < text_.size() && word_char(text_[stop]))
                ++stop;
            const std::string_view unit_text = text_.substr(pos_, stop - pos_);
            const bool has_unit = !unit_text.empty() && unit_text != "and" && unit_text != "or";
            std::string why;
            const auto u = has_unit ? parse_unit(unit_text, &why) : std::optional<Unit>(Unit{});
            if (!u)
                fail(why);
            const std::string_view number(first, static_cast<std::size_t>(end - first));
            const auto si = checked_si(v, *u, number, has_unit ? unit_text : std::string_view(), &why);
            if (!si)
                fail(why);
            r.value = *si;
            r.dim = u->dim;
            if (has_unit)
                pos_ = stop;
            return r;
        }
        const std::string_view name = peek_word();
        if (name.empty())
            fail("unexpected '" + std::string(text_.substr(pos_, 1)) + "'");
        pos_ += name.size();
        last_name_ = std::string(name);
        std::string why;
        const auto r = resolve_(name, why);
        if (!r)
            fail(why);
        return *r;
    }

    std::string_view text_;
    const NameResolver& resolve_;
    std::size_t pos_ = 0;
    int depth_ = 0;
    Condition* c_ = nullptr;
    std::string last_name_;
};

Condition Condition::parse(std::string_view text, const NameResolver& resolve)
{
    return ConditionParser(text, resolve).run();
}

std::vector<SignalId> Condition::signals() const
{
    std::vector<SignalId> out;
    for (const auto& n : nodes_)
        if (n.op == Node::Op::compare)
            for (const auto* r : {&n.a, &n.b})
                if (r->kind == ValueRef::Kind::signal)
                    out.push_back(r->index);
    return out;
}

} // namespace kestrel
