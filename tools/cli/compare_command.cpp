// `kestrel compare RUN.csv REF.csv [options]`: see engine/io/compare.h.
#include "io/compare.h"

#include <iostream>
#include <string>
#include <vector>

int command_compare(const std::vector<std::string>& args)
{
    return kestrel::compare_main(args, std::cout, std::cerr);
}
