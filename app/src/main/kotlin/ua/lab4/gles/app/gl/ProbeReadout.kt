package ua.lab4.gles.app.gl

import ua.lab4.gles.engine.lighting.ProbeReading

/**
 * Hands the vector probe's numbers from the GL thread to the UI thread without allocating per frame, at most once per
 * [intervalNanos] (10 times a second by default): the GL thread [publish]es after each frame into one shared
 * [ProbeReading] (every light's terms and their sum, under a lock) and, when they changed and no earlier request is
 * still waiting, asks [onChanged] to read them after the given delay (milliseconds: what is left of the interval
 * since the last [read]). The UI always reads the newest numbers. [onChanged] is called on the GL thread; it should post to the UI thread with that delay.
 */
class ProbeReadout(
    private val intervalNanos: Long = DEFAULT_INTERVAL_NANOS,
    private val nanoTime: () -> Long = { System.nanoTime() },
    private val onChanged: (delayMillis: Long) -> Unit
) {
    private val lock = Any()
    private val shared = ProbeReading()
    private var shown = false
    private var pending = false
    private var lastRead = Long.MIN_VALUE / 2

    /** GL thread: the frame just drawn showed the probe ([shown]) with [reading]; notifies when that differs. */
    fun publish(shown: Boolean, reading: ProbeReading) {
        var delayNanos = -1L
        synchronized(lock) {
            val changed = shown != this.shown || (shown && !reading.sameAs(shared))
            if (changed) {
                this.shown = shown
                if (shown) shared.set(reading)
            }
            if (changed && !pending) {
                pending = true
                delayNanos = (lastRead + intervalNanos - nanoTime()).coerceAtLeast(0L)
            }
        }
        if (delayNanos >= 0) onChanged(delayNanos / NANOS_PER_MILLI)
    }

    /** UI thread: copies the newest numbers into [into]; returns whether a probe is shown. */
    fun read(into: ProbeReading): Boolean = synchronized(lock) {
        pending = false
        lastRead = nanoTime()
        if (shown) into.set(shared)
        shown
    }

    private companion object {
        const val NANOS_PER_MILLI = 1_000_000L
        const val DEFAULT_INTERVAL_NANOS = 100 * NANOS_PER_MILLI
    }
}
