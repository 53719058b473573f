-- luacheck (Debian: lua-check) over the Lua a user writes: controllers (scripts/),
-- scenarios (examples/) and models (models/). Run it as `luacheck scripts examples
-- models`; the test Lua.LuacheckIsClean (tests/CMakeLists.txt) does.

-- What the sandbox gives every file (bindings/lua_state.cpp): the safe base functions,
-- math, string, table and utf8; no io, os, load or dofile. A script that reaches for
-- them is flagged here before it fails at run time.
stds.scoutsim = {
  read_globals = {
    "assert", "error", "ipairs", "next", "pairs", "pcall", "print", "rawequal", "rawget",
    "rawlen", "rawset", "select", "setmetatable", "getmetatable", "tonumber", "tostring",
    "type", "xpcall", "_VERSION", "_G", "math", "string", "table", "utf8",
  },
}
std = "scoutsim"
max_line_length = 100

-- Controllers may require("name") from scripts/lib/ (or lib/ next to them).
files["scripts"] = { read_globals = { "require" } }
-- Scenario and model files may start from another with base("other.lua").
files["examples"] = { read_globals = { "base" } }
files["models"] = { read_globals = { "base" } }
-- The LuaLS declarations (never run) declare what they describe.
files["scripts/types"] = { globals = { "base" }, unused_args = false, max_line_length = false }
