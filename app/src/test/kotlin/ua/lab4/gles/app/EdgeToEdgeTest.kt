package ua.lab4.gles.app

import android.graphics.Insets
import android.graphics.Rect
import android.view.View
import android.view.WindowInsets
import org.junit.Assert.assertEquals
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.Robolectric
import org.robolectric.RobolectricTestRunner
import org.robolectric.Shadows.shadowOf
import org.robolectric.annotation.Config

/**
 * Android 15+ draws a targetSdk-35+ app edge to edge: the window's insets reach the app. Dispatched to the decor view
 * as the system would, they must keep the toolbar's content, the GL view and the hint clear of the status bar,
 * the navigation bar (bottom in portrait with gesture or 3-button navigation, a side in landscape) and the cutout.
 */
@RunWith(RobolectricTestRunner::class)
class EdgeToEdgeTest {
    private fun bounds(view: View): Rect {
        val xy = IntArray(2).also { view.getLocationInWindow(it) }
        return Rect(xy[0], xy[1], xy[0] + view.width, xy[1] + view.height)
    }

    private fun insets(status: Insets, navigation: Insets, cutout: Insets = Insets.NONE): WindowInsets =
        WindowInsets.Builder()
            .setInsets(WindowInsets.Type.statusBars(), status)
            .setInsets(WindowInsets.Type.navigationBars(), navigation)
            .setInsets(WindowInsets.Type.displayCutout(), cutout)
            .build()

    /** Dispatches [insets], lays out, and checks every view against the [safe] rectangle of the window. */
    private fun check(insets: WindowInsets, safe: (Int, Int) -> Rect) {
        Robolectric.buildActivity(MainActivity::class.java).setup().use { c ->
            val activity = c.get()
            val decor = activity.window.decorView
            decor.dispatchApplyWindowInsets(insets)
            decor.requestLayout()
            shadowOf(android.os.Looper.getMainLooper()).idle()
            val window = Rect(0, 0, decor.width, decor.height)
            val area = safe(window.width(), window.height())
            val toolbarContent = bounds(activity.screen.toolbar).apply { top += activity.screen.toolbar.paddingTop }
            for ((name, r) in listOf(
                "toolbar content" to toolbarContent,
                "GL view" to bounds(activity.glView!!),
                "hint" to bounds(activity.stageLayout!!.hintBox)
            )) {
                assertTrue("$name $r must lie inside the safe area $area of $window", area.contains(r))
                assertTrue("$name is laid out: $r", r.width() > 0 && r.height() > 0)
            }
            assertTrue(
                "the GL view starts below the toolbar",
                bounds(activity.glView!!).top >= bounds(activity.screen.toolbar).bottom
            )
            assertEquals(
                "the hint sits at the bottom of the GL view",
                bounds(activity.glView!!).bottom,
                bounds(activity.stageLayout!!.hintBox).bottom
            )
        }
    }

    @Test
    @Config(qualifiers = "w411dp-h914dp-port-xxhdpi")
    fun `portrait with a 3-button navigation bar`() =
        check(insets(Insets.of(0, 72, 0, 0), Insets.of(0, 0, 0, 144))) { w, h -> Rect(0, 72, w, h - 144) }

    @Test
    @Config(qualifiers = "w411dp-h914dp-port-xxhdpi")
    fun `portrait with gesture navigation and a top cutout`() =
        check(insets(Insets.of(0, 96, 0, 0), Insets.of(0, 0, 0, 48), Insets.of(0, 110, 0, 0))) { w, h ->
            Rect(0, 110, w, h - 48)
        }

    @Test
    @Config(qualifiers = "w914dp-h411dp-land-xxhdpi")
    fun `landscape with the navigation bar on the right and the cutout on the left`() =
        check(insets(Insets.of(0, 72, 0, 0), Insets.of(0, 0, 144, 0), Insets.of(110, 0, 0, 0))) { w, h ->
            Rect(110, 72, w - 144, h)
        }
}
