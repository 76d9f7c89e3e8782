// The one error type of the loaders: it says where (file, line, element) and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace kestrel {

class LoadError : public std::runtime_error {
public:
    LoadError(std::string file, int line, std::string element, std::string message)
        : std::runtime_error(format(file, line, element, message)), file_(std::move(file)), line_(line),
          element_(std::move(element)), message_(std::move(message))
    {
    }

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& element() const { return element_; }
    const std::string& message() const { return message_; }

    // Compiler style: "c172.xml:42: error: <wheel name="nose">: <stiffness> must be positive"
    static std::string format(const std::string& file, int line, const std::string& element, const std::string& message)
    {
        std::string text = file;
        if (line > 0) {
            text.push_back(':');
            text.append(std::to_string(line));
        }
        text.append(": error: ");
        if (!element.empty()) {
            text.append(element);
            text.append(": ");
        }
        text.append(message);
        return text;
    }

private:
    std::string file_;
    int line_;
    std::string element_;
    std::string message_;
};

} // namespace kestrel
