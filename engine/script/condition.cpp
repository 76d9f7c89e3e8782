#include "script/condition.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace kestrel {

// Recursive descent over:  or := and ('or' and)* ; and := unary ('and' unary)* ;
// unary := 'not' unary | '(' or ')' | operand cmp operand ; operand := name | number [unit].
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
            fail("unexpected '" + std::string(text_.substr(pos_)) + "'");
        return c;
    }

private:
    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::invalid_argument("in condition '" + std::string(text_) + "': " + what);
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

    std::uint32_t parse_or()
    {
        std::uint32_t left = parse_and();
        while (take_keyword("or")) {
            Condition::Node n;
            n.op = Condition::Node::Op::any;
            n.left = left;
            n.right = parse_and();
            left = add(n);
        }
        return left;
    }

    std::uint32_t parse_and()
    {
        std::uint32_t left = parse_unary();
        while (take_keyword("and")) {
            Condition::Node n;
            n.op = Condition::Node::Op::all;
            n.left = left;
            n.right = parse_unary();
            left = add(n);
        }
        return left;
    }

    std::uint32_t parse_unary()
    {
        if (take_keyword("not")) {
            Condition::Node n;
            n.op = Condition::Node::Op::negate;
            n.left = parse_unary();
            return add(n);
        }
        skip_space();
        if (pos_ < text_.size() && text_[pos_] == '(') {
            ++pos_;
            const std::uint32_t inner = parse_or();
            skip_space();
            if (pos_ >= text_.size() || text_[pos_] != ')')
                fail("missing ')'");
            ++pos_;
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
                fail("malformed number at '" + std::string(text_.substr(pos_)) + "'");
            pos_ = static_cast<std::size_t>(end - text_.data());
            ValueRef r;
            r.kind = ValueRef::Kind::constant;
            r.value = v;
            // A unit may follow: anything up to a space, a parenthesis or a comparison.
            skip_space();
            std::size_t stop = pos_;
            while (stop < text_.size() && word_char(text_[stop]))
                ++stop;
            const std::string_view unit_text = text_.substr(pos_, stop - pos_);
            if (!unit_text.empty() && unit_text != "and" && unit_text != "or") {
                std::string why;
                const auto u = parse_unit(unit_text, &why);
                if (!u)
                    fail(why);
                r.value = v * u->scale + u->offset;
                r.dim = u->dim;
                pos_ = stop;
            }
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
