package ua.lab4.gles.app.check

import android.app.Activity
import android.app.AlertDialog
import android.graphics.Bitmap
import android.graphics.Color
import android.graphics.Typeface
import android.text.SpannableString
import android.text.style.LeadingMarginSpan
import android.util.TypedValue
import android.view.View
import android.widget.LinearLayout
import android.widget.ScrollView
import android.widget.TextView
import ua.lab4.gles.R
import ua.lab4.gles.engine.check.CheckTable
import ua.lab4.gles.engine.check.CheckWords
import ua.lab4.gles.engine.check.DeviceCheckResult
import ua.lab4.gles.engine.check.Verdict

/**
 * The device check's result screen: a dialog (the system keeps it inside the system bars) whose content scrolls
 * down — the verdict first, large, in words; then the engine's table ([CheckTable.rows], in the app's language), a
 * view per row that wraps at the dialog's width, so nothing scrolls sideways at 360 dp and font 2.0 (the judged
 * frames are in the saved PNG). TalkBack reads the verdict, then each row as one sentence. UI thread.
 */
object CheckDialog {
    fun show(activity: Activity, result: DeviceCheckResult): AlertDialog {
        val pad = dp(activity, PADDING_DP)
        val content = LinearLayout(activity).apply {
            orientation = LinearLayout.VERTICAL
            setPadding(pad, pad / 2, pad, pad)
            addView(verdictView(activity, result))
            for (row in CheckTable.rows(result, words(activity))) addView(rowView(activity, row))
        }
        return AlertDialog.Builder(activity)
            .setTitle(R.string.check_title)
            .setView(ScrollView(activity).apply { addView(content) })
            .setPositiveButton(android.R.string.ok, null)
            .show()
    }

    /** The judged frames as a Bitmap (the PNG saved beside the JSON); 1 × 1 when there are none. */
    fun bitmap(result: DeviceCheckResult): Bitmap {
        val p = result.picture ?: return Bitmap.createBitmap(1, 1, Bitmap.Config.ARGB_8888)
        val argb = IntArray(p.pixels.size) { p.pixels[it] or OPAQUE }
        return Bitmap.createBitmap(argb, p.width, p.height, Bitmap.Config.ARGB_8888)
    }

    /** The table's words in the app's language. */
    fun words(activity: Activity): CheckWords =
        if (activity.resources.configuration.locales[0].language == "uk") CheckWords.UKRAINIAN else CheckWords.ENGLISH

    /** The verdict's word large and in its colour, what it means below it in the body's size. */
    private fun verdictView(activity: Activity, result: DeviceCheckResult) = LinearLayout(activity).apply {
        orientation = LinearLayout.VERTICAL
        val words = when (result.verdict) {
            Verdict.PASS -> R.string.check_verdict_pass
            Verdict.FAIL -> R.string.check_verdict_fail
            Verdict.ERROR -> R.string.check_verdict_error
        }
        val all = activity.getString(words)
        val colon = all.indexOf(": ").let { if (it < 0) all.length else it }
        val word = all.substring(0, colon)
        val meaning = all.substring(minOf(colon + 2, all.length))
        addView(
            TextView(activity).apply {
                text = word
                setTextSize(TypedValue.COMPLEX_UNIT_SP, VERDICT_SP)
                setTypeface(typeface, Typeface.BOLD)
                setTextColor(if (result.verdict == Verdict.PASS) PASS_COLOR else FAIL_COLOR)
            }
        )
        addView(
            TextView(activity).apply {
                text = meaning
                setPadding(0, 0, 0, dp(activity, PADDING_DP) / 2)
            }
        )
        contentDescription = activity.getString(words)
    }

    /** A row of the table in the body's size, wrapped lines indented; an empty row is a gap between the parts. */
    private fun rowView(activity: Activity, row: String): View = if (row.isEmpty()) {
        View(activity).apply { minimumHeight = dp(activity, PADDING_DP) / 2 }
    } else {
        TextView(activity).apply {
            // a hanging indent: a row's first word (a case's verdict) stands out when the row wraps
            val indent = LeadingMarginSpan.Standard(0, dp(activity, INDENT_DP))
            text = SpannableString(row).apply { setSpan(indent, 0, length, 0) }
            setTextSize(TypedValue.COMPLEX_UNIT_SP, TABLE_SP)
        }
    }

    private fun dp(activity: Activity, dp: Float): Int =
        TypedValue.applyDimension(TypedValue.COMPLEX_UNIT_DIP, dp, activity.resources.displayMetrics).toInt()

    private const val PADDING_DP = 16f
    private const val INDENT_DP = 24f
    private const val VERDICT_SP = 22f
    private const val TABLE_SP = 14f
    private const val OPAQUE = -0x1000000
    private val PASS_COLOR = Color.rgb(0x2E, 0x9D, 0x4F)
    private val FAIL_COLOR = Color.rgb(0xD0, 0x3A, 0x2F)
}
