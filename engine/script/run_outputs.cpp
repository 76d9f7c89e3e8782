#include "script/run_outputs.h"

#include "io/output_lock.h"

#include <stdexcept>

namespace kestrel {

void check_outputs(const Scenario& s, const std::filesystem::path& out_dir)
{
    for (const OutputSpec& o : s.outputs) {
        const std::filesystem::path path = out_dir / o.file;
        check_no_links_below(out_dir, path);
        std::error_code ec;
        for (const std::filesystem::path& input : {s.file, s.vehicle->file})
            if (std::filesystem::equivalent(path, input, ec) ||
                std::filesystem::equivalent(CsvWriter::partial_path(path), input, ec))
                throw std::runtime_error(path.string() + ": error: the output <output file=\"" + o.file +
                                         "\"> would overwrite the input " + input.string() + "; give another --out");
    }
}

std::vector<std::unique_ptr<CsvWriter>> open_outputs(const Scenario& s, const std::filesystem::path& out_dir,
                                                     const RunProgress* resume)
{
    std::vector<std::unique_ptr<CsvWriter>> writers;
    for (std::size_t i = 0; i < s.outputs.size(); ++i) {
        const OutputSpec& o = s.outputs[i];
        writers.push_back(std::make_unique<CsvWriter>());
        if (resume) {
            writers.back()->open_with(out_dir / o.file, resume->outputs[i], resume->output_rows[i]);
            continue;
        }
        std::vector<std::string> header;
        for (const auto& c : o.columns)
            header.push_back(c.header);
        writers.back()->open(out_dir / o.file, header);
    }
    return writers;
}

} // namespace kestrel
