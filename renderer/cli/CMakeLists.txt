add_library(glint_cli_commands STATIC gpu_options.cpp devices_command.cpp render_command.cpp
            compare_command.cpp trace_test_command.cpp reference_command.cpp
            blue_noise_command.cpp material_command.cpp)
target_link_libraries(glint_cli_commands PUBLIC glint_pipeline glint_reference glint_blue_noise glint_material_bake CLI11::CLI11 PRIVATE glint_warnings)

add_executable(glint main.cpp)
target_link_libraries(glint PRIVATE glint_cli_commands glint_warnings)
target_sources(glint_cli_commands PRIVATE report_command.cpp)
target_link_libraries(glint_cli_commands PRIVATE glint_report)
# The benchmark harness's subcommands (bench/harness).
target_sources(glint_cli_commands PRIVATE sweep_command.cpp merge_command.cpp record_command.cpp
               history_command.cpp baseline_command.cpp gate_command.cpp)
target_link_libraries(glint_cli_commands PRIVATE glint_harness)
