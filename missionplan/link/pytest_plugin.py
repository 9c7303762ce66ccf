"""pytest plugin (entry point ``pytest11``): fixtures that start mock vehicles."""
