# CLI tests run the built binary; see tests/cli/*.sh (added with the CLI).
