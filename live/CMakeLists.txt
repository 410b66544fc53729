# subtask::live — the live view's Foxglove WebSocket server (docs/live.md): the protocol without a
# socket, and the server on websocketpp over standalone Asio (Debian's libwebsocketpp-dev and
# libasio-dev, header-only). No DDS here: `subtask view` feeds it from its readers.
find_package(websocketpp REQUIRED)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
find_package(Threads REQUIRED)
subtask_add_library(live src/foxglove_protocol.cpp src/websocket_server.cpp)
target_include_directories(subtask_live SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR} ${ASIO_INCLUDE_DIR})
target_link_libraries(subtask_live PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
