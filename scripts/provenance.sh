# Sourced by the scripts that write generated figures, after they set $root:
# `commit` is the short HEAD, with "+changes" when anything outside docs/
# differs from it, and `machine` the cores, memory and system these figures
# were measured on.
commit="$(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet HEAD -- . ':!docs' || echo '+changes')"
machine="$(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo), $(. /etc/os-release; echo "$PRETTY_NAME")"
