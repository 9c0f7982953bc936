package ua.lab4.gles.engine.scene

/**
 * Animation time that only runs while resumed, so the Pyramid continues from where it was after a pause (and after a
 * restart, via [elapsedSeconds] / [restore]). Kept in Long nanoseconds and handed out as Double seconds: exact to
 * well under a microsecond up to [MAX_SECONDS] (about 31 years), so the turn stays even however long the app runs
 * (a Float of seconds froze most frames after ~3 days). [nanoTime] is a monotonic source in nanoseconds.
 * Thread-safe: the UI thread pauses and resumes it, the GL thread reads it.
 */
public class AnimationClock(private val nanoTime: () -> Long = { System.nanoTime() }) {
    private var accumulatedNanos = 0L
    private var resumedAt: Long? = null

    /** Seconds of running time so far (never negative). */
    @Synchronized
    public fun elapsedSeconds(): Double {
        val running = resumedAt?.let { (nanoTime() - it).coerceAtLeast(0L) } ?: 0L
        return (accumulatedNanos + running) / NANOS_PER_SECOND
    }

    /** Starts (or continues) counting; does nothing when already running. */
    @Synchronized
    public fun resume() {
        if (resumedAt == null) resumedAt = nanoTime()
    }

    /** Stops counting; the time so far is kept. */
    @Synchronized
    public fun pause() {
        resumedAt?.let { accumulatedNanos += (nanoTime() - it).coerceAtLeast(0L) }
        resumedAt = null
    }

    /**
     * Sets the elapsed time to [seconds] (restoring saved state). Garbage is bounded: NaN, infinities and negative
     * values count as 0, anything above [MAX_SECONDS] as [MAX_SECONDS]; the clock then runs on from there.
     */
    @Synchronized
    public fun restore(seconds: Double) {
        val sane = if (seconds.isNaN() || seconds < 0.0) 0.0 else seconds.coerceAtMost(MAX_SECONDS)
        accumulatedNanos = (sane * NANOS_PER_SECOND).toLong().coerceIn(0L, MAX_NANOS)
        if (resumedAt != null) resumedAt = nanoTime()
    }

    public companion object {
        /** The longest time [restore] accepts: 1e9 s (about 31.7 years); a Long of nanoseconds holds 292 years. */
        public const val MAX_SECONDS: Double = 1e9
        private const val NANOS_PER_SECOND = 1_000_000_000.0
        private const val MAX_NANOS = 1_000_000_000L * 1_000_000_000L
    }
}
