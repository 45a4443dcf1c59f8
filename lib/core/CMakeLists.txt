target_sources(marea PRIVATE Expression.cpp)
