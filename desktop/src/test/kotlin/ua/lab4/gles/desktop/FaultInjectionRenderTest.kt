package ua.lab4.gles.desktop

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertNotNull
import org.junit.jupiter.api.Assertions.assertNull
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.gl.HeadlessContext
import ua.lab4.gles.desktop.gl.LwjglGl
import ua.lab4.gles.desktop.gl.OffscreenTarget
import ua.lab4.gles.engine.gl.CheckedGl
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.testing.FaultyGl

/**
 * Faults injected into the real renderer on Mesa: an error during the warm-up must not leave its 1×1 scissor on
 * (the error colour then painted one pixel and left the rest undefined), and the same context draws the scene again
 * as soon as the fault is gone, without a new surface.
 */
@ExtendWith(NeedsHeadlessGl::class)
class FaultInjectionRenderTest {
    private fun errorPixel(): Int {
        val c = LightingRenderer.ERROR_COLOR
        fun byte(v: Float) = (v * 255f + 0.5f).toInt()
        return (byte(c[0]) shl 16) or (byte(c[1]) shl 8) or byte(c[2])
    }

    @Test
    fun `a warm-up error paints the whole frame in the error colour, then the scene comes back`() {
        HeadlessContext().use {
            OffscreenTarget(W, H).use { target ->
                val faulty = FaultyGl(LwjglGl())
                val renderer = LightingRenderer(CheckedGl(faulty))
                target.bind()
                faulty.failingDraws = true
                renderer.onSurfaceCreated()
                renderer.onSurfaceChanged(W, H)
                assertNotNull(renderer.failure)
                renderer.drawFrame(0.0)
                val broken = target.read().pixels
                val error = errorPixel()
                val wrong = broken.count { (it and 0xFFFFFF) != error }
                assertEquals(0, wrong, "pixels not in the error colour (of ${broken.size})")

                faulty.failingDraws = false
                renderer.lab.select(Mode.DIFFUSE)
                renderer.drawFrame(0.0)
                assertNull(renderer.failure, "${renderer.failure}")
                val drawn = target.read().pixels
                assertTrue(drawn.count { (it and 0xFFFFFF) == error } < drawn.size / 100, "the scene is drawn")
                renderer.release()
            }
        }
    }

    private companion object {
        const val W = 96
        const val H = 160
    }
}
