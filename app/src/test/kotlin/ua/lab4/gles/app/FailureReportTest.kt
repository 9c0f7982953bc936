package ua.lab4.gles.app

import org.junit.Assert.assertEquals
import org.junit.Assert.assertNull
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.Robolectric
import org.robolectric.RobolectricTestRunner
import org.robolectric.Shadows.shadowOf
import org.robolectric.annotation.Config
import ua.lab4.gles.app.gl.ConfigSizes
import ua.lab4.gles.app.gl.GlesRenderer
import ua.lab4.gles.app.gl.ProbeReadout
import ua.lab4.gles.app.gl.SurfaceFormat
import ua.lab4.gles.engine.gl.CheckedGl
import ua.lab4.gles.engine.gl.GlConstants
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.render.RenderFailure
import ua.lab4.gles.engine.scene.AnimationClock
import ua.lab4.gles.engine.testing.RecordingGl

/**
 * GL failures reach the screen: the renderer reports a change of the engine's failure after onSurfaceCreated AND after
 * every frame (once per change, null when drawing works again, with or without a new surface); the failing frame is the
 * error colour; the hint tells "shaders could not be built" from "a GL call failed" and clears when drawing works
 * again.
 */
@RunWith(RobolectricTestRunner::class)
class FailureReportTest {
    private val reports = mutableListOf<RenderFailure?>()

    private fun renderer(fake: RecordingGl) =
        GlesRenderer(LightingRenderer(CheckedGl(fake)), AnimationClock(), ProbeReadout { }) { reports += it }

    @Test
    fun `a GL error mid-frame is reported after that frame, once, and cleared by a new surface`() {
        val fake = RecordingGl()
        val r = renderer(fake)
        r.onSurfaceCreated(null, null)
        r.onSurfaceChanged(null, 100, 200)
        r.onDrawFrame(null)
        assertTrue("nothing to report while drawing works", reports.isEmpty())
        fake.nextError = GlConstants.GL_OUT_OF_MEMORY
        r.onDrawFrame(null)
        assertEquals(1, reports.size)
        assertEquals(RenderFailure.Kind.GL_CALL, reports[0]!!.kind)
        assertTrue(reports[0]!!.detail, reports[0]!!.detail.contains("GL_OUT_OF_MEMORY"))
        assertEquals(
            "the failing frame ends in the error colour",
            LightingRenderer.ERROR_COLOR[0],
            fake.lastClearColor[0]
        )
        r.onDrawFrame(null)
        assertEquals("the next frame draws again (the fault is gone): reported once", 2, reports.size)
        assertNull("drawing came back without a new surface", reports[1])
        r.onDrawFrame(null)
        r.onSurfaceCreated(null, null)
        assertEquals("nothing changed, nothing more to report", 2, reports.size)
    }

    @Test
    fun `shaders that do not build are reported as such after onSurfaceCreated`() {
        val r = renderer(RecordingGl().apply { compileStatus = 0 })
        r.onSurfaceCreated(null, null)
        assertEquals(RenderFailure.Kind.SHADERS, reports.single()!!.kind)
    }

    @Test
    fun `the hint says which failure it is and clears when drawing works again`() {
        Robolectric.buildActivity(MainActivity::class.java).setup().use { c ->
            val activity = c.get()
            val stage = activity.stageController!! // where the GL view posts its events
            val normal = activity.screen.hint.text.toString()
            stage.onFailureChanged(
                RenderFailure(RenderFailure.Kind.GL_CALL, "glDrawArrays failed: GL_OUT_OF_MEMORY")
            )
            val gl = activity.screen.hint.text.toString()
            assertTrue(gl, gl.startsWith("An OpenGL ES call failed while drawing") && gl.contains("GL_OUT_OF_MEMORY"))
            stage.onFailureChanged(RenderFailure(RenderFailure.Kind.SHADERS, "phong.frag did not compile"))
            val shaders = activity.screen.hint.text.toString()
            assertTrue(shaders, shaders.startsWith("The shaders could not be built") && shaders.contains("phong.frag"))
            shadowOf(activity).clickMenuItem(ua.lab4.gles.R.id.mode_pyramid)
            assertTrue("it stays in every mode", activity.screen.hint.text.startsWith("The shaders could not be built"))
            stage.onFailureChanged(null)
            val back = activity.screen.hint.text.toString()
            assertTrue(back, back.startsWith("Cres = F(D)·(0.30·Ca·Cp + 0.40·cosθ·C·Cp + 0.30·cos²⁰⁰α·C)"))
            assertTrue(normal, normal.startsWith("Cres = F(D)·(0.30·Ca·Cp + 0.70·cosθ·C·Cp)"))
        }
    }

    @Test
    fun `without an accepted surface format the hint names the config drawn with, the deepest`() {
        Robolectric.buildActivity(MainActivity::class.java).setup().use { c ->
            val offered = listOf(ConfigSizes(5, 6, 5, 0, 0), ConfigSizes(10, 10, 10, 2, 0), ConfigSizes(4, 4, 4, 4, 8))
            assertEquals("EglConfigChooser draws with this one", 2, SurfaceFormat.fallback(offered))
            c.get().stageController!!.onNoSurfaceFormat(offered)
            val hint = c.get().screen.hint.text.toString()
            assertTrue(hint, hint.contains(offered[2].toString()))
            assertTrue(hint, !hint.contains(offered[0].toString()))
        }
    }

    @Test
    @Config(qualifiers = "uk")
    fun `the failure is in Ukrainian too`() {
        Robolectric.buildActivity(MainActivity::class.java).setup().use { c ->
            c.get().stageController!!.onFailureChanged(RenderFailure(RenderFailure.Kind.GL_CALL, "x"))
            assertTrue(c.get().screen.hint.text.startsWith("Виклик OpenGL ES завершився помилкою"))
        }
    }

    @Test
    fun `the EGL config is picked with fallbacks, RGBX accepted, else the one with the most depth`() {
        val rgba24 = ConfigSizes(8, 8, 8, 8, 24)
        val rgba16 = ConfigSizes(8, 8, 8, 8, 16)
        val rgb565 = ConfigSizes(5, 6, 5, 0, 16)
        val noDepth = ConfigSizes(8, 8, 8, 8, 0)
        val rgb888 = ConfigSizes(8, 8, 8, 0, 24)
        assertEquals(2, SurfaceFormat.pick(listOf(noDepth, rgb565, rgba24, rgba16)))
        assertEquals(2, SurfaceFormat.pick(listOf(noDepth, rgb565, rgba16)))
        assertEquals(1, SurfaceFormat.pick(listOf(noDepth, rgb565)))
        assertEquals(0, SurfaceFormat.pick(listOf(ConfigSizes(8, 8, 8, 8, 32))))
        assertEquals("RGBX8888 + D24 is a normal phone format", 1, SurfaceFormat.pick(listOf(noDepth, rgb888)))
        assertEquals(1, SurfaceFormat.pick(listOf(rgba16, rgb888)))
        assertEquals(-1, SurfaceFormat.pick(listOf(noDepth, ConfigSizes(10, 10, 10, 2, 0))))
        assertEquals(-1, SurfaceFormat.pick(emptyList()))
        val odd = listOf(ConfigSizes(5, 6, 5, 0, 0), ConfigSizes(10, 10, 10, 2, 0), ConfigSizes(4, 4, 4, 4, 8))
        assertEquals("no accepted format: the deepest depth", 2, SurfaceFormat.fallback(odd))
        assertEquals("equal depth: more colour", 1, SurfaceFormat.fallback(odd.take(2)))
        assertEquals(-1, SurfaceFormat.fallback(emptyList()))
    }
}
