# Bridge alert integration (nodes/bridge/): IEC 61162-1 sentences, IEC 61162-450 UDP framing,
# the middleware-free AlertPublisher, the input allow-list and audit log, and the Signal K feed.
# Depends on sim_core's AlertManager, POSIX sockets, Debian's nlohmann-json and Boost.Beast (HTTP
# and WebSocket for Signal K; both header only); no middleware.
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
add_library(holdwatch_bridge STATIC nmea0183.cpp alert_sentences.cpp iec61162_450.cpp alert_source.cpp
            alert_publisher.cpp input_guard.cpp audit_log.cpp http_client.cpp websocket_client.cpp
            signalk_client.cpp)
target_include_directories(holdwatch_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holdwatch_bridge PUBLIC holdwatch_sim_core nlohmann_json::nlohmann_json
                      PRIVATE Boost::headers Threads::Threads)
holdwatch_project_target(holdwatch_bridge)

add_executable(holdwatch_signalk_demo signalk_demo_main.cpp)
target_link_libraries(holdwatch_signalk_demo PRIVATE holdwatch_bridge)
holdwatch_project_target(holdwatch_signalk_demo)

# The bridge node's app (nodes/bridge/bridge_app.*): the alert mirror, the HRM roll source and
# the app on any transport, the measured list for Signal K, plus its command-line options (shared
# by the node and the CLI).
add_library(holdwatch_bridge_app STATIC alert_mirror.cpp hrm_roll.cpp list_estimate.cpp bridge_app.cpp bridge_options.cpp)
target_link_libraries(holdwatch_bridge_app PUBLIC holdwatch_bridge holdwatch_transport)
holdwatch_project_target(holdwatch_bridge_app)
