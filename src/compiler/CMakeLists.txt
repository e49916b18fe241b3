# libcrypto (OpenSSL) gives bundle.cpp the SHA-256 of each source in manifest.json.
pkg_check_modules(CRYPTO REQUIRED IMPORTED_TARGET libcrypto)
optio_module(compiler DEPS optio_usecase optio_pddl optio_rules PRIVATE_DEPS nlohmann_json::nlohmann_json PkgConfig::CRYPTO)
