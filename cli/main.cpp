// throwkit -- whole-body throw planning for humanoid robots (command-line entry point).
#include "commands.hpp"
#include "common.hpp"

#include <throwkit/robots/errors.hpp>

#include <CLI/CLI.hpp>

#include <csignal>
#include <exception>
#include <iostream>

int main(int argc, char** argv)
{
    // Over a file-size limit (ulimit -f) a write fails with EFBIG and the command reports it (exit 2, no partial
    // file) instead of the process dying of SIGXFSZ.
    std::signal(SIGXFSZ, SIG_IGN);
    CLI::App app{"throwkit: plan whole-body throws for humanoid robots with sparse reachable maps"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "throwkit 0.1.0");
    throwkit::cli::registerRobotCommands(app);
#ifdef THROWKIT_HAVE_WALKING
    throwkit::cli::registerWalkCommand(app);
#endif
#ifdef THROWKIT_HAVE_COLLISION
    throwkit::cli::registerCollisionCommands(app);
#endif
#ifdef THROWKIT_HAVE_SRM
    throwkit::cli::registerSrmCommands(app);
#endif
#ifdef THROWKIT_HAVE_PLANNERS
    throwkit::cli::registerThrowCommands(app);
    throwkit::cli::registerKeyframeCommand(app);
#endif
    if (argc > 1 && argv[1][0] != '-')
    {
        bool known = false;
        for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
            known |= sub->get_name() == argv[1];
        if (!known)
        {
            std::cerr << "error: unknown command '" << argv[1] << "'; run `throwkit --help` for the commands\n";
            return 2;
        }
    }
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::CallForHelp& e)
    {
        return app.exit(e);
    }
    catch (const CLI::CallForAllHelp& e)
    {
        return app.exit(e);
    }
    catch (const CLI::CallForVersion& e)
    {
        return app.exit(e);
    }
    catch (const throwkit::cli::CommandFailed& e)
    {
        return e.code;
    }
    catch (const CLI::ParseError& e)
    {
        // Malformed flags are bad input: exit 2 with CLI11's message (it names the flag).
        std::cerr << "error: " << e.what() << "\n";
        std::cerr << "run with --help for usage\n";
        return 2;
    }
    catch (const throwkit::InputError& e)
    {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
    catch (const throwkit::InfeasibleError& e)
    {
        std::cerr << "infeasible: " << e.what() << "\n";
        return 1;
    }
    catch (const std::bad_alloc&)
    {
        std::cerr << "error: out of memory\n";
        return 2;
    }
    catch (const std::exception& e)
    {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
