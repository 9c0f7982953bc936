package ua.lab4.gles.engine.render

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertNotNull
import org.junit.jupiter.api.Assertions.assertNull
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.gl.CheckedGl
import ua.lab4.gles.engine.testing.FaultyGl
import ua.lab4.gles.engine.testing.RecordingGl

/**
 * Faults injected into GL calls (issue 20): the warm-up's 1×1 scissor never outlives an error, and a failure clears
 * as soon as a frame draws again, without a new surface (preserveEGLContextOnPause keeps the context).
 */
class FailureRecoveryTest {
    private val raw = RecordingGl()
    private val faulty = FaultyGl(raw)
    private val renderer = LightingRenderer(CheckedGl(faulty))

    @Test
    fun `an error during the warm-up leaves no scissor on, and the error colour covers the frame`() {
        faulty.failingDraws = true
        renderer.onSurfaceCreated()
        assertNotNull(renderer.failure)
        assertFalse(faulty.scissorOn, "the warm-up's 1x1 scissor is still on")
        renderer.onSurfaceChanged(100, 200)
        renderer.drawFrame(0.0)
        assertFalse(faulty.scissorOn)
        assertEquals(LightingRenderer.ERROR_COLOR.toList(), raw.lastClearColor.take(3))
    }

    @Test
    fun `after a warm-up error the next working frame draws the scene and clears the failure`() {
        faulty.failingDraws = true
        renderer.onSurfaceCreated()
        renderer.onSurfaceChanged(100, 200)
        faulty.failingDraws = false
        raw.reset()
        renderer.drawFrame(0.0)
        assertNull(renderer.failure, "${renderer.failure}")
        assertTrue(raw.count("glDrawArrays") > 0)
        assertEquals(LightingRenderer.BACKGROUND.toList(), raw.lastClearColor.take(3))
        assertFalse(faulty.scissorOn)
    }

    @Test
    fun `a failure while drawing clears when drawing works again, without a new surface`() {
        renderer.onSurfaceCreated()
        renderer.onSurfaceChanged(100, 200)
        renderer.drawFrame(0.0)
        faulty.failingDraws = true
        renderer.drawFrame(0.0)
        assertEquals(RenderFailure.Kind.GL_CALL, renderer.failure?.kind)
        renderer.drawFrame(0.0)
        assertNotNull(renderer.failure, "still failing")
        faulty.failingDraws = false
        raw.reset()
        renderer.drawFrame(0.0)
        assertNull(renderer.failure)
        assertEquals(0, raw.count("glCompileShader"), "the GL objects were kept: nothing rebuilt")
        assertEquals(LightingRenderer.BACKGROUND.toList(), raw.lastClearColor.take(3))
        raw.reset()
        renderer.drawFrame(0.0)
        assertEquals(0, raw.count("glScissor") + raw.count("glEnable"), "steady again: no retry work")
    }
}
