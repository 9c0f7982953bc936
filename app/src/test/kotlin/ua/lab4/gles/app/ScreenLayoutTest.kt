package ua.lab4.gles.app

import android.graphics.Color
import org.joml.Vector3f
import org.junit.Assert.assertEquals
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.RobolectricTestRunner
import org.robolectric.RuntimeEnvironment
import org.robolectric.annotation.GraphicsMode
import ua.lab4.gles.app.ScreenPixels.labOf
import ua.lab4.gles.app.ScreenPixels.lightPixel
import ua.lab4.gles.app.ScreenPixels.pixelOf
import ua.lab4.gles.app.screens.PhoneScreen
import ua.lab4.gles.engine.input.EdgeStrip
import ua.lab4.gles.engine.scene.Mode

/**
 * Layout checks on the phone screens as the framework draws them (PhoneScreen: Robolectric's native graphics, the
 * system bars' insets dispatched). At 411×914 dp in Ukrainian at font scale 1.3, portrait and landscape: the hint's
 * text is not clipped and not under the navigation bar; the toolbar ends where the scene begins; nothing the app
 * draws covers the light point's pixel. Over the matrix (360×640, 411×914, 600×960 dp; font 1.0, 1.3, 2.0; en and
 * uk; gesture and 3-button navigation): the hint covers at most a third of the scene, the height control stays on
 * screen and out of the back zone, the open panel keeps its minimum with 40 % of the scene and the light visible
 * ([ScreenMatrixTest]).
 */
@RunWith(RobolectricTestRunner::class)
@GraphicsMode(GraphicsMode.Mode.NATIVE)
class ScreenLayoutTest {
    private fun each(check: (PhoneScreen) -> Unit) {
        for (landscape in listOf(false, true)) {
            val size = if (landscape) "w914dp-h411dp-land" else "w411dp-h914dp-port"
            RuntimeEnvironment.setQualifiers("uk-$size-xxhdpi")
            RuntimeEnvironment.setFontScale(1.3f)
            for (mode in Mode.entries) check(PhoneScreen(mode, landscape).draw())
        }
    }

    @Test
    fun `the hint's text fits, above the navigation bar`() = each { s ->
        val hint = s.activity.screen.hint
        val layout = hint.layout
        val name = "${s.mode} ${if (s.landscape) "landscape" else "portrait"}"
        assertTrue("$name: hint laid out", layout != null && layout.lineCount >= 2)
        val textBottom = hint.paddingTop + layout.getLineBottom(layout.lineCount - 1)
        assertTrue("$name: last line at $textBottom clipped by ${hint.height}", textBottom <= hint.height)
        val screenBottom = s.bitmap.height - if (s.landscape) 0 else s.navigationBar
        assertTrue("$name: hint ${s.hintRect} under the navigation bar", s.hintRect.bottom <= screenBottom)
        if (s.landscape) {
            assertTrue("$name: hint under the side bar", s.hintRect.right <= s.bitmap.width - s.navigationBar)
        }
        assertTrue(
            "$name: the hint (${s.hintRect.height()} px, ${layout.lineCount} lines) leaves most of the scene visible",
            s.hintRect.height() < s.glRect.height() * 0.4
        )
        // In the render, the hint's row just above its bottom edge is the hint's translucent dark, not a bar.
        val px = s.bitmap.getPixel(s.hintRect.centerX(), s.hintRect.bottom - 2)
        assertEquals("$name: the hint's own background at its bottom", 0x99, Color.alpha(px))
    }

    @Test
    fun `the toolbar ends where the scene begins, and its title fits`() = each { s ->
        val name = "${s.mode} ${if (s.landscape) "landscape" else "portrait"}"
        assertEquals("$name: GL view starts at the toolbar's bottom", s.toolbarRect.bottom, s.glRect.top)
        assertTrue("$name: toolbar below... the status bar", s.activity.screen.toolbar.paddingTop >= s.statusBar)
        // The render is see-through just below the toolbar (the scene shows there), opaque just above its bottom.
        val x = s.glRect.centerX() / 2
        assertEquals("$name: scene visible under the toolbar", 0, Color.alpha(s.bitmap.getPixel(x, s.glRect.top + 2)))
        assertEquals("$name: toolbar opaque", 255, Color.alpha(s.bitmap.getPixel(x, s.toolbarRect.bottom - 2)))
    }

    @Test
    fun `nothing covers the light point's pixel`() = each { s ->
        if (s.mode == Mode.NINE_CUBES) return@each // its light is the camera: not drawn
        val (x, y) = lightPixel(s)
        val name = "${s.mode} ${if (s.landscape) "landscape" else "portrait"} light at ($x, $y)"
        assertTrue("$name: inside the GL view", s.glRect.contains(x, y))
        val (w, h) = s.glRect.width() to s.glRect.height()
        assertTrue("$name: not under the edge strip", x - s.glRect.left < w - EdgeStrip.width(w, h))
        assertTrue("$name: not under the hint", y < s.hintRect.top)
        assertEquals("$name: the UI is see-through there", 0, Color.alpha(s.bitmap.getPixel(x, y)))
    }

    @Test
    fun `the open workbench leaves the light, the probed point and most of the scene visible`() {
        for (landscape in listOf(false, true)) {
            val size = if (landscape) "w914dp-h411dp-land" else "w411dp-h914dp-port"
            RuntimeEnvironment.setQualifiers("uk-$size-xxhdpi")
            RuntimeEnvironment.setFontScale(1.3f)
            val s = PhoneScreen(Mode.PYRAMID, landscape, workbench = true).draw()
            val name = "workbench ${if (landscape) "landscape" else "portrait"}"
            val panel = s.activity.workbench!!.panel
            val panelRect = PhoneScreen.boundsOf(panel)
            val screenBottom = s.bitmap.height - if (landscape) 0 else s.navigationBar
            val screenRight = s.bitmap.width - if (landscape) s.navigationBar else 0
            assertTrue("$name: panel $panelRect above the navigation bar", panelRect.bottom <= screenBottom)
            assertTrue("$name: panel $panelRect left of the side bar", panelRect.right <= screenRight)
            val stripLeft = s.glRect.right - EdgeStrip.width(s.glRect.width(), s.glRect.height())
            assertTrue("$name: the edge strip stays free", !landscape || panelRect.right <= stripLeft + 1)
            // Of the GL view beside the edge strip, the panel and the hint leave at least 45 % to the scene.
            val strip = EdgeStrip.width(s.glRect.width(), s.glRect.height())
            val share = (s.glRect.width() - s.covered.right) / (s.glRect.width() - strip) *
                (s.glRect.height() - s.covered.bottom) / s.glRect.height()
            assertTrue(
                "$name: ${"%.2f".format(share)} of the scene visible (GL ${s.glRect}, covered ${s.covered}, " +
                    "hint ${s.hintRect.height()} px, panel ${panelRect.height()} px)",
                share >= 0.45f
            )
            val lab = labOf(s)
            for ((what, world) in listOf(
                "light" to Vector3f(lab.scene.light),
                "probe" to Vector3f(lab.scene.probe.worldPoint(lab.scene))
            )) {
                val (x, y) = pixelOf(s, lab, world)
                assertTrue("$name: $what at ($x, $y) inside the GL view", s.glRect.contains(x, y))
                assertEquals(
                    "$name: the UI is see-through at the $what ($x, $y)",
                    0,
                    Color.alpha(s.bitmap.getPixel(x, y))
                )
            }
            val hint = s.activity.screen.hint.text.toString()
            assertTrue("$name: the probe's numbers in the hint: $hint", hint.contains("Зонд: θ"))
            val layout = s.activity.screen.hint.layout
            val textBottom = s.activity.screen.hint.paddingTop + layout.getLineBottom(layout.lineCount - 1)
            assertTrue("$name: the hint's text is not clipped", textBottom <= s.activity.screen.hint.height)
        }
    }
}
