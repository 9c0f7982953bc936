package ua.lab4.gles.app.check

import android.graphics.Bitmap
import android.graphics.Canvas
import android.graphics.Color
import android.view.View
import android.view.ViewGroup
import android.widget.HorizontalScrollView
import android.widget.TextView
import java.io.File
import org.junit.Assert.assertEquals
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.Robolectric
import org.robolectric.RobolectricTestRunner
import org.robolectric.RuntimeEnvironment
import org.robolectric.annotation.GraphicsMode
import ua.lab4.gles.app.MainActivity
import ua.lab4.gles.engine.check.CaseResult
import ua.lab4.gles.engine.check.Verdict

/**
 * The device check's result screen drawn by the real framework on a small phone (360 × 640 dp, font scale 2.0) and
 * a big one (411 × 891 dp, font 1.0), portrait and landscape, Ukrainian and English, written to
 * target/check-screen/ to be looked at. Nothing may need sideways scrolling: no view reaches past the window's
 * right edge, no line of text is wider than its view, no horizontal scroller; the verdict and the first case are on
 * the first screenful; one row per case, its verdict first, each row one view (TalkBack reads it as one sentence).
 */
@RunWith(RobolectricTestRunner::class)
@GraphicsMode(GraphicsMode.Mode.NATIVE)
class CheckScreenTest {
    private class Phone(val w: Int, val h: Int, val font: Float, val landscape: Boolean, val language: String) {
        val width get() = if (landscape) h else w
        val height get() = if (landscape) w else h
        val qualifiers get() = "$language-w${width}dp-h${height}dp-${if (landscape) "land" else "port"}-xxhdpi"
        override fun toString() = "${width}x$height-font${font.toInt()}-$language"
    }

    private val phones = listOf(false, true).flatMap { land ->
        listOf("uk", "en").flatMap { lang -> listOf(Phone(360, 640, 2f, land, lang), Phone(411, 891, 1f, land, lang)) }
    }

    @Test
    fun `the result screen fits every width with nothing to scroll sideways, a row per case, verdict first`() {
        val problems = mutableListOf<String>()
        for (phone in phones) {
            RuntimeEnvironment.setQualifiers(phone.qualifiers)
            RuntimeEnvironment.setFontScale(phone.font)
            for (verdict in listOf(Verdict.PASS, Verdict.FAIL)) problems += draw(phone, verdict)
        }
        assertEquals("${problems.size} problems", emptyList<String>(), problems)
    }

    /** Shows the dialog on [phone], saves its picture, and says what does not fit. */
    private fun draw(phone: Phone, verdict: Verdict): List<String> = Robolectric.buildActivity(
        MainActivity::class.java
    ).setup().use { c ->
        val activity = c.get()
        val result = fakeResult(verdict)
        val dialog = CheckDialog.show(activity, result)
        val decor = dialog.window!!.decorView
        val density = activity.resources.displayMetrics.density
        val width = (phone.width * density).toInt()
        val height = (phone.height * density).toInt()
        decor.measure(
            View.MeasureSpec.makeMeasureSpec(width, View.MeasureSpec.AT_MOST),
            View.MeasureSpec.makeMeasureSpec(height, View.MeasureSpec.AT_MOST)
        )
        decor.layout(0, 0, decor.measuredWidth, decor.measuredHeight)
        val bitmap = Bitmap.createBitmap(width, height, Bitmap.Config.ARGB_8888)
        Canvas(bitmap).apply { drawColor(Color.DKGRAY) }.also { decor.draw(it) }
        val dir = File("target/check-screen").apply { mkdirs() }
        File(dir, "check-$verdict-$phone.png").outputStream().use {
            bitmap.compress(Bitmap.CompressFormat.PNG, 100, it)
        }
        dialog.dismiss()
        problems("$phone $verdict", decor, width, height, result.cases)
    }

    private fun problems(where: String, decor: View, width: Int, height: Int, cases: List<CaseResult>) = buildList {
        if (decor.measuredWidth > width) add("$where: the dialog is ${decor.measuredWidth} px wide > $width")
        val texts = views(decor).filterIsInstance<TextView>().filter { it.text.isNotEmpty() }
        for (v in views(decor)) {
            if (v is HorizontalScrollView) add("$where: a horizontal scroller")
            val right = leftIn(decor, v) + v.width
            if (v.visibility == View.VISIBLE && right > width) {
                add("$where: ${v.javaClass.simpleName} '${text(v)}' ends at $right > $width")
            }
        }
        for (t in texts) {
            val room = t.width - t.totalPaddingLeft - t.totalPaddingRight
            val layout = t.layout ?: continue
            for (i in 0 until layout.lineCount) {
                if (layout.getLineMax(i) > room + 1) add("$where: '${t.text}' line $i is wider than its view")
            }
        }
        val verdict = texts.first()
        if (topIn(decor, verdict) + verdict.height > height) add("$where: the verdict is below the first screenful")
        val rows = texts.filter { Regex("^(PASS|FAIL|ERROR)  ").containsMatchIn(it.text) }
        if (rows.size != cases.size) add("$where: ${rows.size} case rows, not ${cases.size}: ${rows.map { it.text }}")
        val first = rows.firstOrNull()
        if (first != null && topIn(decor, first) + first.height > height) add("$where: no case on the first screen")
        for ((row, case) in rows.zip(cases)) {
            if (!row.text.startsWith(case.verdict.name)) add("$where: '${row.text}' does not start with its verdict")
        }
    }

    /** [v]'s left edge in [decor]'s coordinates, ignoring any scroll (what a wider-than-the-window child shows). */
    private fun leftIn(decor: View, v: View): Int = if (v === decor) 0 else v.left + leftIn(decor, v.parent as View)

    private fun topIn(decor: View, v: View): Int = if (v === decor) 0 else v.top + topIn(decor, v.parent as View)

    private fun text(v: View) = (v as? TextView)?.text ?: ""

    private fun views(v: View): List<View> =
        listOf(v) + if (v is ViewGroup) (0 until v.childCount).flatMap { views(v.getChildAt(it)) } else emptyList()
}
