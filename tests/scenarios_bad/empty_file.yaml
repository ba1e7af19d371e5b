# expect-error: empty_file.yaml: the file is empty: expected a map of scenario keys (name, robots, formation, ...)
