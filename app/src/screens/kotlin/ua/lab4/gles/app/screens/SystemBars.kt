package ua.lab4.gles.app.screens

import android.graphics.Canvas
import android.graphics.Color
import android.graphics.Insets
import android.graphics.Paint
import android.graphics.Rect
import android.graphics.RectF
import android.view.WindowInsets

/**
 * The system bars of a phone screen, as Android 15+ lays them over an edge-to-edge app: a transparent status bar
 * (light icons: a clock and a battery) and either 3-button navigation (a translucent dark scrim behind the buttons,
 * at the bottom in portrait, at the right in landscape) or, with [gestureNavigation], the thin gesture bar and the
 * back gesture's zones along both sides. Sizes in pixels at [density].
 */
class SystemBars(private val density: Float, private val landscape: Boolean, val gestureNavigation: Boolean) {
    val statusBar: Int = (STATUS_DP * density).toInt()
    val navigationBar: Int = ((if (gestureNavigation) GESTURE_BAR_DP else NAVIGATION_DP) * density).toInt()

    /** With gesture navigation: the back gesture's zone along each side (0 with 3 buttons). */
    val backZone: Int = if (gestureNavigation) (BACK_ZONE_DP * density).toInt() else 0

    /** The 3-button bar sits at the right in landscape; the gesture bar is always at the bottom. */
    val navigationRight: Boolean get() = landscape && !gestureNavigation

    /** What the bars are, for the screen's JSON. */
    val description: String get() = if (gestureNavigation) GESTURE_BARS else BUTTON_BARS

    /** The insets the system dispatches to the app's window for these bars. */
    fun insets(): WindowInsets {
        val navigation = if (navigationRight) Insets.of(0, 0, navigationBar, 0) else Insets.of(0, 0, 0, navigationBar)
        val gestures = if (gestureNavigation) Insets.of(backZone, statusBar, backZone, navigationBar) else navigation
        return WindowInsets.Builder()
            .setInsets(WindowInsets.Type.statusBars(), Insets.of(0, statusBar, 0, 0))
            .setInsets(WindowInsets.Type.navigationBars(), navigation)
            .setInsets(WindowInsets.Type.systemGestures(), gestures)
            .build()
    }

    /** Paints the bars over a [width] × [height] screen drawn on [canvas]. */
    fun paint(canvas: Canvas, width: Int, height: Int) {
        val icons = Paint(Paint.ANTI_ALIAS_FLAG).apply {
            color = Color.WHITE
            textSize = 14f * density
        }
        canvas.drawText("12:00", 16f * density, statusBar * 0.7f, icons)
        canvas.drawRect(width - 34f * density, statusBar * 0.3f, width - 16f * density, statusBar * 0.7f, icons)
        if (gestureNavigation) { // a transparent bar with the home handle
            val handle = RectF(
                width / 2f - 54f * density,
                height - navigationBar / 2f - 2f * density,
                width / 2f + 54f * density,
                height - navigationBar / 2f + 2f * density
            )
            canvas.drawRoundRect(handle, 2f * density, 2f * density, icons)
            return
        }
        val bar = if (landscape) {
            Rect(width - navigationBar, 0, width, height)
        } else {
            Rect(0, height - navigationBar, width, height)
        }
        canvas.drawRect(bar, Paint().apply { color = NAV_SCRIM })
        icons.textAlign = Paint.Align.CENTER
        icons.textSize = 20f * density
        for ((i, glyph) in listOf("\u25C1", "\u25CB", "\u25A1").withIndex()) {
            val f = (i + 1) / 4f
            val (x, y) = if (landscape) {
                bar.exactCenterX() to bar.top + bar.height() * (1 - f)
            } else {
                bar.left + bar.width() * f to bar.exactCenterY()
            }
            canvas.drawText(glyph, x, y + icons.textSize / 3f, icons)
        }
    }

    companion object {
        const val STATUS_DP = 24f
        const val NAVIGATION_DP = 48f
        const val GESTURE_BAR_DP = 24f
        const val BACK_ZONE_DP = 32f
        const val NAV_SCRIM = 0x99000000.toInt()
        const val BUTTON_BARS =
            "status bar transparent over the app's toolbar; 3-button navigation bar with a translucent dark scrim"
        const val GESTURE_BARS =
            "status bar transparent over the app's toolbar; gesture navigation (handle, back zones at the sides)"
    }
}
