target_sources(marea PRIVATE)
