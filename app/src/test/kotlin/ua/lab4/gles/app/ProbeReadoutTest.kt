package ua.lab4.gles.app

import org.joml.Vector3f
import org.junit.Assert.assertEquals
import org.junit.Assert.assertFalse
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.RobolectricTestRunner
import ua.lab4.gles.app.gl.GlesRenderer
import ua.lab4.gles.app.gl.ProbeReadout
import ua.lab4.gles.engine.gl.CheckedGl
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.lighting.ProbeReading
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.scene.AnimationClock
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.testing.RecordingGl

/**
 * The probe's numbers from the GL thread to the hint: GlesRenderer hands them to the readout after every frame;
 * the readout asks the UI only on a change and only once until the UI has read (a 60 fps Pyramid posts at most once
 * per UI turn), and the UI always reads the newest numbers.
 */
@RunWith(RobolectricTestRunner::class)
class ProbeReadoutTest {
    @Test
    fun `each frame's numbers reach the readout, asked for once until read`() {
        var asks = 0
        val readout = ProbeReadout(intervalNanos = 0L) { asks++ }
        val engine = LightingRenderer(CheckedGl(RecordingGl()))
        val clock = AnimationClock().apply { resume() }
        val r = GlesRenderer(engine, clock, readout) { }
        r.onSurfaceCreated(null, null)
        r.onSurfaceChanged(null, 1080, 2400)
        r.onDrawFrame(null)
        assertEquals("no probe: nothing to tell", 0, asks)

        val lab = engine.lab
        lab.select(Mode.PYRAMID)
        lab.update(0.0)
        val xy = FloatArray(2)
        assertTrue(ScreenRay().project(lab.viewProjection, Vector3f(0.1f, 0.55f, 0.45f), 1080, 2400, xy))
        assertTrue(lab.probeAt(xy[0], xy[1]))
        r.onDrawFrame(null)
        assertEquals(1, asks)
        val seen = ProbeReading()
        Thread.sleep(20) // the Pyramid turns: the next frames have new numbers
        r.onDrawFrame(null)
        r.onDrawFrame(null)
        assertEquals("asked once until the UI reads", 1, asks)
        assertTrue(readout.read(seen))
        assertEquals("the newest numbers", engine.probeTerms.color, seen.first.color)
        assertEquals(engine.probeReading.color, seen.color)
        Thread.sleep(20)
        r.onDrawFrame(null)
        assertEquals("after a read, a change asks again", 2, asks)
        lab.clearProbe()
        readout.read(seen)
        r.onDrawFrame(null)
        assertEquals(3, asks)
        assertFalse("the probe is gone", readout.read(seen))
    }
}
