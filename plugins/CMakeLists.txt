chute_add_plugin(static_line static_line/static_line.c)
