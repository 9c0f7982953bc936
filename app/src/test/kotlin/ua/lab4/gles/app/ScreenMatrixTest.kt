package ua.lab4.gles.app

import android.graphics.Color
import org.junit.Assert.assertEquals
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.RobolectricTestRunner
import org.robolectric.RuntimeEnvironment
import org.robolectric.annotation.GraphicsMode
import ua.lab4.gles.app.ScreenPixels.lightPixel
import ua.lab4.gles.app.screens.PhoneScreen
import ua.lab4.gles.engine.scene.Mode

/**
 * The phone screens over the matrix (360×640, 411×914, 600×960 dp; font 1.0, 1.3, 2.0; en and uk; gesture and
 * 3-button navigation), portrait and landscape: the hint covers at most a third of the scene, the height control
 * stays on screen and out of the back zone, the open panel keeps its minimum with 40 % of the scene and the light
 * visible. The 411×914 checks: [ScreenLayoutTest].
 */
@RunWith(RobolectricTestRunner::class)
@GraphicsMode(GraphicsMode.Mode.NATIVE)
class ScreenMatrixTest {
    /** One phone of the matrix: portrait size in dp, font scale, language, navigation. */
    private data class Phone(val w: Int, val h: Int, val font: Float, val language: String, val gestures: Boolean)

    /**
     * The matrix: 360×640, 411×914 and a 600×960 tablet at font scale 1.0, 1.3 and 2.0 in Ukrainian (the longer
     * language) with gesture navigation; and the hardest phone (360×640, font 2.0) in English and with 3 buttons.
     */
    private val matrix = buildList {
        for ((w, h) in listOf(360 to 640, 411 to 914, 600 to 960)) {
            for (font in listOf(1f, 1.3f, 2f)) add(Phone(w, h, font, "uk", gestures = true))
        }
        add(Phone(360, 640, 2f, "en", gestures = true))
        add(Phone(360, 640, 2f, "uk", gestures = false))
        add(Phone(360, 640, 2f, "en", gestures = false))
    }

    private fun onEveryPhone(check: (Phone, Boolean) -> Unit) {
        for (phone in matrix) {
            for (landscape in listOf(false, true)) {
                val size = if (landscape) "w${phone.h}dp-h${phone.w}dp-land" else "w${phone.w}dp-h${phone.h}dp-port"
                RuntimeEnvironment.setQualifiers("${phone.language}-$size-xxhdpi")
                RuntimeEnvironment.setFontScale(phone.font)
                check(phone, landscape)
            }
        }
    }

    @Test
    fun `over the matrix the hint covers at most a third, the height control and the light stay free`() =
        onEveryPhone { phone, landscape ->
            val s = PhoneScreen(Mode.DIFFUSE, landscape, gestureNavigation = phone.gestures).draw()
            val name = "$phone ${if (landscape) "landscape" else "portrait"}"
            assertTrue(
                "$name: hint ${s.hintRect} over a third of ${s.glRect}",
                s.hintRect.height() <= s.glRect.height() / 3 + 1
            )
            val screen = android.graphics.Rect(
                0,
                0,
                s.bitmap.width,
                s.bitmap.height - if (s.navigationRight) 0 else s.navigationBar
            )
            if (s.navigationRight) screen.right -= s.navigationBar
            assertTrue("$name: hint ${s.hintRect} on screen $screen", screen.contains(s.hintRect))
            val control = PhoneScreen.boundsOf(s.activity.stageLayout!!.heightControl)
            assertTrue("$name: height control $control on screen", screen.contains(control))
            assertTrue(
                "$name: height control $control out of the back zone",
                control.right <= s.bitmap.width - s.backZone
            )
            assertTrue(
                "$name: height control $control is 48 dp",
                control.height() >= 48 * s.activity.resources.displayMetrics.density
            )
            assertTrue(
                "$name: the hint does not cover the control",
                !android.graphics.Rect.intersects(control, s.hintRect)
            )
            val (x, y) = lightPixel(s)
            assertTrue("$name: light at ($x, $y) free of the hint ${s.hintRect}", !s.hintRect.contains(x, y))
            assertTrue("$name: light at ($x, $y) free of the control $control", !control.contains(x, y))
            assertEquals("$name: the UI is see-through at the light", 0, Color.alpha(s.bitmap.getPixel(x, y)))
        }

    @Test
    fun `over the matrix the open panel keeps its minimum on screen and 40 percent of the scene stays visible`() =
        onEveryPhone { phone, landscape ->
            val s = PhoneScreen(Mode.PYRAMID, landscape, workbench = true, gestureNavigation = phone.gestures).draw()
            val name = "$phone ${if (landscape) "landscape" else "portrait"} workbench"
            val density = s.activity.resources.displayMetrics.density
            val panel = PhoneScreen.boundsOf(s.activity.workbench!!.panel)
            val screen = android.graphics.Rect(
                0,
                0,
                s.bitmap.width,
                s.bitmap.height - if (s.navigationRight) 0 else s.navigationBar
            )
            if (s.navigationRight) screen.right -= s.navigationBar
            assertTrue("$name: panel $panel on screen $screen", screen.contains(panel))
            val usable = if (landscape) panel.width() else panel.height()
            val stage = if (landscape) s.glRect.width() else s.glRect.height()
            assertTrue("$name: panel $usable px", usable >= minOf(160 * density, 0.35f * stage) - 1)
            val control = PhoneScreen.boundsOf(s.activity.stageLayout!!.heightControl)
            assertTrue(
                "$name: the panel leaves the height control free",
                !android.graphics.Rect.intersects(control, panel)
            )
            val controlFoot = s.glRect.right - control.left
            val share = (s.glRect.width() - s.covered.right) / (s.glRect.width() - controlFoot) *
                (s.glRect.height() - s.covered.bottom) / s.glRect.height()
            assertTrue("$name: ${"%.2f".format(share)} of the scene visible", share >= 0.4f)
            val (x, y) = lightPixel(s)
            assertEquals("$name: the light at ($x, $y) is not covered", 0, Color.alpha(s.bitmap.getPixel(x, y)))
        }
}
