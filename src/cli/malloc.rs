//! The window's malloc arenas (Linux with glibc only; elsewhere nothing is done).
//!
//! glibc gives each thread that allocates its own arena (up to 8 per core) and keeps memory freed in an
//! arena for that arena's next use. In the window the software rasteriser (Mesa's llvmpipe and lavapipe,
//! the only renderer on a machine without a GPU) allocates and frees a few MiB per frame on its own
//! threads, so freed memory piled up in several arenas and the resident size crept while the live heap
//! stayed flat: measured by `scripts/soak.sh` under heaptrack (live heap 32–45 MiB each minute, no trend,
//! while the resident size grew 172 → 180 MiB in 20 min). With two arenas the creep is smaller, not gone:
//! +0.75 % in 20 min on GL, +4.8 % over an hour on lavapipe where the earlier hour gave +6.8 % (README
//! "The soak", which also names what is left).
//! So the window asks glibc for at most [`ARENAS`] arenas before any thread starts — what the
//! `MALLOC_ARENA_MAX` environment variable does; a user who sets that variable (or `GLIBC_TUNABLES`)
//! keeps their own choice. The command-line commands are left alone (`sweep` allocates on every core).

/// Arenas the window uses: the main thread's and one for the others (the simulation thread, the
/// rasteriser's threads).
pub const ARENAS: i32 = 2;

/// Limits glibc's arenas to [`ARENAS`]; call before the window starts any thread.
pub fn limit_arenas() {
    if std::env::var_os("MALLOC_ARENA_MAX").is_some() || std::env::var_os("GLIBC_TUNABLES").is_some() {
        return;
    }
    imp::set_arena_max(ARENAS);
}

#[cfg(all(target_os = "linux", target_env = "gnu"))]
#[allow(unsafe_code)] // the one foreign call of the crate; see Cargo.toml [lints.rust]
mod imp {
    use std::ffi::c_int;

    /// `M_ARENA_MAX` from glibc's `<malloc.h>` (`#define M_ARENA_MAX -8`).
    const M_ARENA_MAX: c_int = -8;

    unsafe extern "C" {
        /// glibc's `int mallopt(int param, int value)`: returns 1 on success, 0 on error.
        fn mallopt(param: c_int, value: c_int) -> c_int;
    }

    pub fn set_arena_max(arenas: i32) {
        // SAFETY: mallopt takes two integers and touches only malloc's own settings; it is called
        // from the main thread before the window spawns any other, as glibc's manual asks
        // ("MT-Unsafe init"). A refusal (0) leaves glibc's default, which is only a larger footprint.
        let accepted = unsafe { mallopt(M_ARENA_MAX, arenas) };
        if accepted != 1 {
            log::warn!("glibc refused M_ARENA_MAX = {arenas}; the window keeps glibc's default arenas");
        }
    }
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
mod imp {
    pub fn set_arena_max(_arenas: i32) {}
}
