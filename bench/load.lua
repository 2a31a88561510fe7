-- wrk script for bench/load.py: POST a prepared body, time each answer by status.
--
-- Why a script: wrk's own latency figures mix the 503s (microseconds) with the served
-- requests (a model call each); the benchmark needs the admitted requests' latency alone.
-- bench/load.py runs wrk with one connection per thread (-t N -c N), so in each thread's
-- Lua state request() and response() strictly alternate and one timestamp suffices.
-- LuaJIT's FFI gives a monotonic microsecond clock (plain Lua has only whole seconds).
--
-- Environment: LOAD_BODY (file with the body), LOAD_CTYPE (its Content-Type),
-- LOAD_OUT (where done() writes the tallies as JSON), LOAD_HONOUR_RETRY_AFTER=1 to wait
-- Retry-After seconds after a 503 before the next request, as the SDK does (its back-off is
-- max(Retry-After, backoff·2^attempt), capped at max_backoff); otherwise no back-off at all.

local ffi = require("ffi")
ffi.cdef [[
typedef struct { long tv_sec; long tv_nsec; } mg_timespec;
int clock_gettime(int clk_id, mg_timespec *tp);
]]
local ts = ffi.new("mg_timespec")
local function now_us()
  ffi.C.clock_gettime(1, ts) -- CLOCK_MONOTONIC
  return tonumber(ts.tv_sec) * 1e6 + tonumber(ts.tv_nsec) / 1e3
end

local fh = assert(io.open(os.getenv("LOAD_BODY"), "rb"))
wrk.method = "POST"
wrk.body = fh:read("*a")
fh:close()
wrk.headers["Content-Type"] = os.getenv("LOAD_CTYPE")

local threads = {}
function setup(thread)
  table.insert(threads, thread)
end

local prepared
local t0 = 0
ok_us = {}         -- latency of every 200, microseconds
shed_lat = {}      -- latency of every 503, microseconds
shed_no_retry_after = 0
other = {}         -- status -> count, anything else

local honour = os.getenv("LOAD_HONOUR_RETRY_AFTER") == "1"
local wait_ms = 0
if honour then
  function delay() -- called after each answer; the next request waits this long
    local d = wait_ms
    wait_ms = 0
    return d
  end
end

function init(args)
  prepared = wrk.format()
end

function request()
  t0 = now_us()
  return prepared
end

function response(status, headers, body)
  local dt = now_us() - t0
  if status == 200 then
    ok_us[#ok_us + 1] = dt
  elseif status == 503 then
    shed_lat[#shed_lat + 1] = dt
    local seen = false
    for k, v in pairs(headers) do
      if string.lower(k) == "retry-after" then
        seen = true
        if honour then wait_ms = 1000 * (tonumber(v) or 1) end
      end
    end
    if not seen then shed_no_retry_after = shed_no_retry_after + 1 end
  else
    other[status] = (other[status] or 0) + 1
  end
end

function done(summary, latency, requests)
  local ok, sh, no_ra, oth = {}, {}, 0, {}
  for _, t in ipairs(threads) do
    for _, v in ipairs(t:get("ok_us")) do ok[#ok + 1] = string.format("%.0f", v) end
    for _, v in ipairs(t:get("shed_lat")) do sh[#sh + 1] = string.format("%.0f", v) end
    no_ra = no_ra + t:get("shed_no_retry_after")
    for k, v in pairs(t:get("other")) do oth[k] = (oth[k] or 0) + v end
  end
  local codes = {}
  for k, v in pairs(oth) do codes[#codes + 1] = string.format('"%d": %d', k, v) end
  local out = assert(io.open(os.getenv("LOAD_OUT"), "w"))
  out:write(string.format(
    '{"ok_us": [%s], "shed_us": [%s], "shed_no_retry_after": %d, ' ..
    '"other": {%s}, "wrk_requests": %d, "wrk_duration_us": %d, "socket_errors": {"connect": %d, ' ..
    '"read": %d, "write": %d, "timeout": %d, "status": %d}}\n',
    table.concat(ok, ", "), table.concat(sh, ", "), no_ra, table.concat(codes, ", "), summary.requests,
    summary.duration, summary.errors.connect, summary.errors.read, summary.errors.write,
    summary.errors.timeout, summary.errors.status))
  out:close()
end
