package ua.lab4.gles.engine.scene

/**
 * Animation time in seconds that only runs while resumed, so the Pyramid continues from where it was after a
 * pause (and after a restart, via [elapsedSeconds] / [restore]). [nanoTime] is a monotonic source in nanoseconds.
 * Thread-safe: the UI thread pauses and resumes it, the GL thread reads it.
 */
class AnimationClock(private val nanoTime: () -> Long = System::nanoTime) {
    private var accumulatedNanos = 0L
    private var resumedAt: Long? = null

    /** Seconds of running time so far. */
    @Synchronized
    fun elapsedSeconds(): Float {
        val running = resumedAt?.let { nanoTime() - it } ?: 0L
        return ((accumulatedNanos + running) / NANOS_PER_SECOND).toFloat()
    }

    /** Starts (or continues) counting; does nothing when already running. */
    @Synchronized
    fun resume() {
        if (resumedAt == null) resumedAt = nanoTime()
    }

    /** Stops counting; the time so far is kept. */
    @Synchronized
    fun pause() {
        resumedAt?.let { accumulatedNanos += nanoTime() - it }
        resumedAt = null
    }

    /** Sets the elapsed time to [seconds] (restoring saved state); negative or non-finite values count as 0. */
    @Synchronized
    fun restore(seconds: Float) {
        accumulatedNanos = if (seconds.isFinite() && seconds > 0f) (seconds * NANOS_PER_SECOND).toLong() else 0L
        if (resumedAt != null) resumedAt = nanoTime()
    }

    private companion object {
        const val NANOS_PER_SECOND = 1_000_000_000.0
    }
}
