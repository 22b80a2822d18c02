// The translation unit that carries the tests' precompiled headers (precompiled.hpp).
