# Claims left behind: a worker killed with SIGKILL mid-frame leaves its claim, which the next
# worker on this machine takes over at once (its process is gone); a claim from another machine
# is taken over only once it is older than --claim-timeout, and a fresh one is left alone.
# Ctrl-C mid-frame leaves no partial frame and no claim, and a report that says so.
source "$(dirname "$0")/lib.sh"

# Two frames with the camera inside a white room, where every path bounces: each takes many
# seconds at the scene's settings, and a fraction of a second with --spp 1 --resolution 8x8.
cat >slow.json <<'JSON'
{
  "animation": { "first_frame": 1, "last_frame": 2 },
  "camera": { "position": [0, 0, 0] },
  "film": { "resolution": [100, 100], "spp": 256 },
  "render": { "max_depth": 16, "rr_start_depth": 16 },
  "output": { "path": "out/slow.####.exr" },
  "materials": { "white": { "type": "diffuse", "albedo": [0.9, 0.9, 0.9] } },
  "objects": [ { "name": "room", "shape": "box", "material": "white", "scale": 10, "spin": { "turns": 0.1 } } ],
  "environment": { "color": [1, 1, 1] }
}
JSON
quick=(--spp 1 --resolution 8x8)
claim=out/.slow.0001.exr.1.claim

# Starts a slow worker in the background and waits until it holds frame 1's claim.
start_slow_worker() {
    "$VERSOR" batch slow.json --threads 2 --report slow.json.report >"$WORK/.stdout" 2>"$STDERR_FILE" &
    worker=$!
    local waited=0
    until [[ -s $claim ]]; do
        kill -0 "$worker" 2>/dev/null || fail "the worker ended before claiming frame 1"
        ((++waited <= 100)) || { kill -KILL "$worker"; fail "the worker did not claim frame 1 within 10 s"; }
        sleep 0.1
    done
    sleep 0.3
}

# SIGKILL mid-frame: the claim stays, no frame; the next worker takes the claim over.
start_slow_worker
kill -KILL "$worker"
wait "$worker" 2>/dev/null || true
[[ -f $claim ]] || fail "the killed worker's claim is gone"
[[ ! -e out/slow.0001.exr ]] || fail "the killed worker left a frame"
run_versor batch slow.json "${quick[@]}" --report b.json
expect_status 0
grep -q "took over the claim of .* pid $worker .*(its process is gone)" b.json || fail "b.json does not say the dead worker's claim was taken over"
expect_dir_holds out slow.0001.exr slow.0002.exr

# A claim of another machine: fresh, it holds the frame; older than --claim-timeout, it is taken over.
rm -rf out && mkdir out
echo '{"host": "farm-node-9", "boot_id": "x", "pid": 4242, "started": "2024-01-01T00:00:00Z"}' >$claim
run_versor batch slow.json "${quick[@]}" --claim-timeout 60 --report c.json
expect_status 0
expect_stderr_contains "claimed by farm-node-9 pid 4242 since 2024-01-01T00:00:00Z, left to it"
grep -q '"status": "claimed-by-other"' c.json || fail "c.json does not say frame 1 was left to its claim"
expect_dir_holds out .slow.0001.exr.1.claim slow.0002.exr
touch -d '5 minutes ago' $claim
run_versor batch slow.json "${quick[@]}" --claim-timeout 60 --report d.json
expect_status 0
grep -q "took over the claim of farm-node-9 pid 4242.*(not refreshed within the claim timeout)" d.json ||
    fail "d.json does not say the stale claim was taken over"
expect_dir_holds out slow.0001.exr slow.0002.exr

# Ctrl-C mid-frame: exit 130, no partial frame, no claim, and the report says interrupted.
rm -rf out
start_slow_worker
interrupt_and_wait "$worker"
expect_status 130
expect_stderr_contains "interrupted; kept every finished frame, no partial frame or claim is left"
expect_empty_dir out
grep -q '"state": "interrupted"' slow.json.report || fail "the report does not say the batch was interrupted"
# The scene and both of its frames.
[[ $(grep -c "\"status\": \"interrupted\"" slow.json.report) == 3 ]] || fail "the report does not mark the scene and both frames interrupted"
exit 0
