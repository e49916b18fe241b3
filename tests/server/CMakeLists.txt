optio_test(server DEPS optio_server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
