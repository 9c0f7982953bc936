package ua.lab4.gles.desktop.report

import ua.lab4.gles.engine.lighting.ProbeText

/** The report's language: Ukrainian (the default, decimal comma) or English (decimal point). [code] is `--lang`'s. */
enum class ReportLanguage(val code: String, val decimalComma: Boolean) {
    UK("uk", true),
    EN("en", false);

    /** [x] with [digits] decimals and this language's decimal separator (0,50 or 0.50). */
    fun number(x: Double, digits: Int = 2): String = ProbeText.number(x, digits, decimalComma)

    /** [x] as TeX: upright, one piece (\mathrm{0,50}), so the equation shows 0,50 without a space after the comma. */
    fun texNumber(x: Double, digits: Int = 2): String = "\\mathrm{${number(x, digits)}}"

    companion object {
        /** The language called [code] (uk or en, any case), or null. */
        fun of(code: String): ReportLanguage? = entries.firstOrNull { it.code.equals(code.trim(), ignoreCase = true) }
    }
}
