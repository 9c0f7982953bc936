package ua.lab4.gles.engine.scene

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Test

class AnimationClockTest {
    private var now = 0L
    private val clock = AnimationClock { now }

    @Test
    fun `time runs only while resumed and continues after a pause`() {
        assertEquals(0f, clock.elapsedSeconds())
        clock.resume()
        now += 2_000_000_000
        assertEquals(2f, clock.elapsedSeconds(), 1e-6f)
        clock.pause()
        now += 60_000_000_000
        assertEquals(2f, clock.elapsedSeconds(), 1e-6f, "paused")
        clock.resume()
        now += 500_000_000
        assertEquals(2.5f, clock.elapsedSeconds(), 1e-6f, "continues from where it was")
    }

    @Test
    fun `restore sets the time and ignores nonsense`() {
        clock.restore(7.5f)
        assertEquals(7.5f, clock.elapsedSeconds(), 1e-6f)
        clock.restore(Float.NaN)
        assertEquals(0f, clock.elapsedSeconds())
        clock.restore(-3f)
        assertEquals(0f, clock.elapsedSeconds())
    }
}
