optio_module(service DEPS optio_executor optio_robot optio_usecase optio_core PRIVATE_DEPS SQLite::SQLite3 date::date-tz nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
