add_subdirectory(exchange)
