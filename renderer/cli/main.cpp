// glint: hybrid renderer and benchmark harness. Exit codes: 0 success, 1 a check failed,
// 2 usage or input error, 3 internal error (a bug or a driver failure).

#include "cli/blue_noise_command.hpp"
#include "cli/commands.hpp"
#include "cli/compare_command.hpp"
#include "cli/harness_commands.hpp"
#include "cli/report_command.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

#include <iostream>

namespace {

std::string versionText() {
    const glint::BuildInfo& info = glint::buildInfo();
    return "glint " + info.version + " (commit " + info.gitCommit +
           (info.gitDirty ? ", dirty" : "") + ", " + info.buildType + ", " + info.compiler + ")";
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("glint: hybrid real-time renderer and benchmark harness", "glint");
    app.set_version_flag("--version", versionText());
    app.require_subcommand(1);
    glint::cli::registerDevicesCommand(app);
    glint::cli::registerRenderCommand(app);
    glint::cli::registerCompareCommand(app);
    glint::cli::registerTraceTestCommand(app);
    glint::cli::registerReferenceCommand(app);
    glint::cli::registerBlueNoiseCommand(app);
    glint::cli::registerMaterialCommand(app);
    glint::cli::registerSweepCommand(app);
    glint::cli::registerMergeCommand(app);
    glint::cli::registerRecordCommand(app);
    glint::cli::registerHistoryCommand(app);
    glint::cli::registerBaselineCommand(app);
    glint::cli::registerGateCommand(app);
    glint::cli::registerReportCommand(app);
    const auto named = [&](CLI::App* command) {
        return argc > 1 && command->get_name() == argv[1];
    };
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands(named).empty()) {
        std::cerr << "glint: unknown subcommand '" << argv[1] << "' (see glint --help)\n";
        return 2;
    }
    try {
        app.parse(argc, argv);
        return 0;
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "glint: " << e.what() << " (see glint --help)\n";
        return 2;
    } catch (const glint::InputError& e) {
        std::cerr << "glint: " << e.what() << "\n";
        return 2;
    } catch (const glint::CheckFailed& e) {
        std::cerr << "glint: check failed: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "glint: internal error: " << e.what() << "\n";
        return 3;
    }
}
