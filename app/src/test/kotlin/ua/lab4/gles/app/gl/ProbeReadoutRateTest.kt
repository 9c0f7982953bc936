package ua.lab4.gles.app.gl

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.lighting.ProbeReading

/**
 * The probe's readout reaches the UI at most about 10 times a second, however fast the frames come (a 120 Hz
 * Pyramid with a probe on): the UI is asked to read after what is left of 100 ms since its last read. Plain JVM,
 * with a fake clock.
 */
class ProbeReadoutRateTest {
    private var now = 0L
    private val scheduled = mutableListOf<Long>() // when (fake ns) each read was asked for

    @Test
    fun `a second of 120 fps changes is read at most 11 times`() {
        lateinit var readout: ProbeReadout
        readout = ProbeReadout(nanoTime = { now }) { delay -> scheduled += now + delay * 1_000_000L }
        val terms = ProbeReading()
        val seen = ProbeReading()
        var reads = 0
        val frame = 1_000_000_000L / 120
        for (i in 0 until 120) {
            now = i * frame
            terms.color.x = i.toDouble() // every frame's numbers differ (the Pyramid turns)
            readout.publish(true, terms)
            // The UI runs what is due: the posted read, once its delay has passed.
            val due = scheduled.filter { it <= now }
            if (due.isNotEmpty()) {
                scheduled.removeAll(due)
                readout.read(seen)
                reads++
            }
        }
        assertTrue(reads in 9..11, "$reads reads in one second")
        assertEquals(119.0 - (119 % 12), seen.color.x, 12.0, "the UI reads recent numbers")
    }

    @Test
    fun `the first change is read at once`() {
        var delay = -1L
        val readout = ProbeReadout(nanoTime = { now }) { delay = it }
        now = 5_000_000_000L
        readout.publish(true, ProbeReading())
        assertEquals(0L, delay)
    }
}
