// kestrel signals FILE: every signal of an aircraft (or of a script's aircraft) with its SI unit.
#include "commands.h"

#include "script/scenario.h"
#include "xml/error.h"

#include <tinyxml2.h>

#include <cstdio>
#include <iostream>

int command_signals(const std::vector<std::string>& args)
{
    if (args.size() != 1 || args[0] == "--help") {
        (args.size() == 1 ? std::cout : std::cerr) << "usage: kestrel signals AIRCRAFT.xml|SCRIPT.xml\n";
        return args.size() == 1 ? 0 : 2;
    }
    std::shared_ptr<const kestrel::Vehicle> vehicle;
    try {
        // A script names its aircraft; an aircraft file is read directly.
        tinyxml2::XMLDocument peek;
        const bool is_script = peek.LoadFile(args[0].c_str()) == tinyxml2::XML_SUCCESS && peek.RootElement() &&
                               std::string(peek.RootElement()->Name()) == "script";
        vehicle = is_script ? kestrel::load_scenario(args[0]).vehicle : kestrel::load_vehicle(args[0]);
    } catch (const kestrel::LoadError& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
    std::printf("%-36s %-10s %-8s %s\n", "signal", "SI unit", "access", "description");
    for (const auto& s : vehicle->signals.all())
        std::printf("%-36s %-10s %-8s %s\n", s.name.c_str(), kestrel::si_unit_name(s.dim).c_str(),
                    s.access == kestrel::SignalAccess::input ? "input" : "computed", s.description.c_str());
    return 0;
}
